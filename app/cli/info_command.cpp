// wltcl-cli info: what a cloud file holds, as JSON.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <limits>

#include "cli_command.h"
#include "wltcl/core/common/input_error.h"
#include "wltcl/core/io/cloud_io.h"

namespace wltcl::cli {

int runInfo(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Describe a PCD or PLY cloud as JSON."));
    parser.addOption({QStringLiteral("cloud"), QStringLiteral("Cloud file (.pcd or .ply)."),
                      QStringLiteral("file")});
    parser.addOption({QStringLiteral("output"), QStringLiteral("Write the JSON here."),
                      QStringLiteral("file")});
    if (!parseArguments(parser, arguments, {QStringLiteral("cloud")})) return kBadInput;

    const std::string path = parser.value(QStringLiteral("cloud")).toStdString();
    core::LoadedCloud loaded;
    try {
        loaded = core::loadCloud(path);
    } catch (const core::InputError& error) {
        printError(error.what());
        return kBadInput;
    }
    float lowest[3] = {std::numeric_limits<float>::max(), std::numeric_limits<float>::max(),
                       std::numeric_limits<float>::max()};
    float highest[3] = {std::numeric_limits<float>::lowest(), std::numeric_limits<float>::lowest(),
                        std::numeric_limits<float>::lowest()};
    std::size_t finite = 0;
    for (const auto& point : *loaded.cloud) {
        if (!std::isfinite(point.x) || !std::isfinite(point.y) || !std::isfinite(point.z)) continue;
        ++finite;
        const float values[3] = {point.x, point.y, point.z};
        for (int axis = 0; axis < 3; ++axis) {
            lowest[axis] = std::min(lowest[axis], values[axis]);
            highest[axis] = std::max(highest[axis], values[axis]);
        }
    }
    nlohmann::json info{{"file", path},
                        {"points", loaded.cloud->size()},
                        {"finite_points", finite},
                        {"has_intensity", loaded.hasIntensity}};
    if (finite > 0)
        info["bounds"] = {{"min", {lowest[0], lowest[1], lowest[2]}},
                          {"max", {highest[0], highest[1], highest[2]}}};
    try {
        writeOutput(parser.value(QStringLiteral("output")), info.dump(2));
    } catch (const core::InputError& error) {
        printError(error.what());
        return kBadInput;
    }
    return kSuccess;
}

}  // namespace wltcl::cli
