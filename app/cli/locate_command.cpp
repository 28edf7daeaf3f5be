// wltcl-cli locate: the 8 key points of the compartment in one cloud.
#include "cli_command.h"
#include "wltcl/core/common/input_error.h"
#include "wltcl/core/io/cloud_io.h"
#include "wltcl/core/keypoints/compartment_locator.h"
#include "wltcl/core/keypoints/locator_result_json.h"

namespace wltcl::cli {

int runLocate(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Locate the truck compartment in a vehicle cloud (world frame: z up, ground at z = 0, "
        "cropped to the vehicle). Prints the result JSON, or writes it with --output."));
    parser.addOption({QStringLiteral("cloud"), QStringLiteral("Vehicle cloud (.pcd or .ply)."),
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
        const auto loaded = core::loadCloud(cloudPath);
        core::LocatorResult result;
        try {
            result = core::CompartmentLocator(parameters).locate(*loaded.cloud);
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
