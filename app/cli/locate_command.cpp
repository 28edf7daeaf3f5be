// wltcl-cli locate: the 8 key points of the compartment in one cloud.
#include "cli_command.h"
#include "wltcl/core/common/input_error.h"
#include "wltcl/core/io/cloud_io.h"
#include "wltcl/core/keypoints/compartment_locator.h"
#include "wltcl/core/keypoints/locator_result_json.h"
#include "wltcl/core/world_frame/parking_area.h"
#include "wltcl/core/world_frame/site_file.h"

namespace wltcl::cli {
namespace {

Eigen::Vector3d parseScannerPosition(const QString& text) {
    const QStringList parts = text.split(QLatin1Char(','));
    Eigen::Vector3d position;
    bool ok = parts.size() == 3;
    for (int i = 0; ok && i < 3; ++i) position[i] = parts[i].trimmed().toDouble(&ok);
    if (!ok || !position.allFinite())
        throw core::InputError("--scanner: expected three numbers x,y,z in metres, got '" + text.toStdString() + "'");
    return position;
}

}  // namespace

int runLocate(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Locate the truck compartment in a vehicle cloud (world frame: z up, ground at z = 0, "
        "cropped to the vehicle), or, with --site, in a scene cloud in the platform frame, which "
        "is first moved to the world frame and cut to the parking area. Prints the result JSON, "
        "or writes it with --output."));
    parser.addOption({QStringLiteral("cloud"), QStringLiteral("Vehicle cloud (.pcd or .ply)."),
                      QStringLiteral("file")});
    parser.addOption({QStringLiteral("site"), QStringLiteral("Site file (from wltcl-cli site)."),
                      QStringLiteral("file")});
    parser.addOption({QStringLiteral("scanner"),
                      QStringLiteral("Without --site: where the scanner stood in the cloud's world frame, "
                                     "x,y,z in metres (lets the locator measure shadows)."),
                      QStringLiteral("x,y,z")});
    parser.addOption({QStringLiteral("params"), QStringLiteral("Locator parameters (JSON)."),
                      QStringLiteral("file")});
    parser.addOption({QStringLiteral("output"), QStringLiteral("Write the result JSON here."),
                      QStringLiteral("file")});
    if (!parseArguments(parser, arguments, {QStringLiteral("cloud")})) return kBadInput;

    try {
        core::LocatorParameters parameters;
        if (parser.isSet(QStringLiteral("params")))
            parameters = core::loadLocatorParameters(parser.value(QStringLiteral("params")).toStdString());
        const std::string cloudPath = parser.value(QStringLiteral("cloud")).toStdString();
        auto loaded = core::loadCloud(cloudPath);
        // The site tells where the scanner stood, which lets the locator measure shadows.
        std::optional<Eigen::Vector3d> scanner;
        if (parser.isSet(QStringLiteral("site"))) {
            const core::Site site = core::loadSite(parser.value(QStringLiteral("site")).toStdString());
            *loaded.cloud = core::cropToParkingArea(*loaded.cloud, site.worldFromPlatform, site.parkingArea);
            scanner = site.worldFromPlatform.translation();
        }
        if (parser.isSet(QStringLiteral("scanner"))) {
            if (scanner) throw core::InputError("--scanner: the site already says where the scanner stood; give one of the two");
            scanner = parseScannerPosition(parser.value(QStringLiteral("scanner")));
        }
        core::LocatorResult result;
        try {
            core::NullProgress quiet;
            result = core::CompartmentLocator(parameters).locate(*loaded.cloud, scanner, quiet);
        } catch (const core::InputError& error) {
            throw core::InputError(cloudPath + ": " + error.what());
        }
        writeOutput(parser.value(QStringLiteral("output")), core::locatorResultToJson(result));
        return result.located() ? kSuccess : kNotFound;
    } catch (const core::InputError& error) {
        printError(error.what());
        return kBadInput;
    }
}

}  // namespace wltcl::cli
