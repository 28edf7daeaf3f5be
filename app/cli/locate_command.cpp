// wltcl-cli locate: the 8 key points of the compartment in one cloud.
#include "cli_command.h"
#include "wltcl/core/common/input_error.h"
#include "wltcl/core/io/cloud_io.h"
#include "wltcl/core/keypoints/compartment_locator.h"
#include "wltcl/core/keypoints/locator_result_json.h"
#include "wltcl/core/world_frame/parking_area.h"
#include "wltcl/core/world_frame/site_file.h"

namespace wltcl::cli {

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
