// wltcl-cli calibrate / simulate-calibration: the rotating platform's LiDAR mounting.
#include <nlohmann/json.hpp>

#include <fstream>
#include <iostream>

#include "cli_command.h"
#include "wltcl/core/calibration/board_finder.h"
#include "wltcl/core/calibration/calibration_file.h"
#include "wltcl/core/calibration/platform_calibration.h"
#include "wltcl/core/common/input_error.h"
#include "wltcl/core/io/atomic_file.h"
#include "wltcl/core/io/cloud_io.h"
#include "wltcl/core/io/json_document.h"
#include "wltcl/core/measurement/raw_sweep_file.h"
#include "wltcl/core/simulation/raw_sweep_simulator.h"
#include "wltcl/core/world_frame/site_file.h"

namespace wltcl::cli {
namespace {

}  // namespace

int runCalibrate(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Calibrate the LiDAR mounting on the rotating platform from 360 deg raw sweeps of planar "
        "boards (Kang & Doh, solved with Ceres). Boxes select the boards in the cloud assembled "
        "with zero parameters. Rotation about and shift along the axis are held, not estimated."));
    parser.addOption({QStringLiteral("raw"), QStringLiteral("Raw sweep file (repeatable)."), QStringLiteral("file")});
    parser.addOption({QStringLiteral("boards"), QStringLiteral("JSON {\"boxes\": [[x0,y0,z0,x1,y1,z1], ...]}."),
                      QStringLiteral("file")});
    parser.addOption({QStringLiteral("auto-boards"),
                      QStringLiteral("Find the boards as the large planar segments instead of --boards.")});
    parser.addOption({QStringLiteral("output"), QStringLiteral("Write the calibration file here (the previous one is kept)."),
                      QStringLiteral("file")});
    if (!parseArguments(parser, arguments, {QStringLiteral("raw")})) return kBadInput;
    if (parser.isSet(QStringLiteral("boards")) == parser.isSet(QStringLiteral("auto-boards"))) {
        printError("give either --boards BOXES.json or --auto-boards");
        return kBadInput;
    }
    try {
        std::vector<core::RawSweep> sweeps;
        for (const QString& file : parser.values(QStringLiteral("raw"))) sweeps.push_back(core::loadRawSweep(file.toStdString()));
        std::vector<core::SelectionRegion> boards;
        if (parser.isSet(QStringLiteral("boards"))) {
            boards = core::readBoardBoxes(parser.value(QStringLiteral("boards")).toStdString());
        } else {
            core::Cloud coarse;
            for (const auto& sweep : sweeps) coarse += core::assembleSweep(sweep, core::LidarMounting{});
            boards = core::findCalibrationBoards(coarse);
            std::cerr << "wltcl-cli: found " << boards.size() << " boards\n";
        }
        const core::CalibrationResult result = core::calibratePlatform(sweeps, boards, core::CalibrationSettings{});
        const std::string created = core::utcNow();
        const std::string text = core::calibrationToJson(result, "calibration-" + created, created);
        if (parser.isSet(QStringLiteral("output")))
            core::writeTextAtomically(parser.value(QStringLiteral("output")).toStdString(), text + "\n", /*keepPrevious=*/true);
        else
            std::cout << text << '\n';
    } catch (const core::InputError& error) {
        printError(error.what());
        return kBadInput;
    }
    return kSuccess;
}

int runAssemble(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Assemble a raw sweep into a cloud in the platform frame (PCD, x y z intensity), with a "
        "calibration file or with zero mounting parameters."));
    parser.addOption({QStringLiteral("raw"), QStringLiteral("Raw sweep file."), QStringLiteral("file")});
    parser.addOption({QStringLiteral("calibration"), QStringLiteral("Calibration file."), QStringLiteral("file")});
    parser.addOption({QStringLiteral("output"), QStringLiteral("PCD file to write."), QStringLiteral("file")});
    if (!parseArguments(parser, arguments, {QStringLiteral("raw"), QStringLiteral("output")})) return kBadInput;
    try {
        core::LidarMounting mounting;
        if (parser.isSet(QStringLiteral("calibration")))
            mounting = core::loadCalibration(parser.value(QStringLiteral("calibration")).toStdString()).mounting;
        const core::Cloud cloud = core::assembleSweep(core::loadRawSweep(parser.value(QStringLiteral("raw")).toStdString()), mounting);
        core::saveCloud(cloud, parser.value(QStringLiteral("output")).toStdString());
        std::cout << "{\"points\": " << cloud.size() << "}\n";
    } catch (const core::InputError& error) {
        printError(error.what());
        return kBadInput;
    }
    return kSuccess;
}

int runSimulateCalibration(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Write a simulated 360 deg calibration sweep of planar boards: sweep.wraw, boxes.json for "
        "calibrate, and truth.json (the paper's Table III mounting)."));
    parser.addOption({QStringLiteral("out"), QStringLiteral("Output folder."), QStringLiteral("dir")});
    parser.addOption({QStringLiteral("boards"), QStringLiteral("Number of boards (default 6)."), QStringLiteral("n")});
    parser.addOption({QStringLiteral("seed"), QStringLiteral("Seed (default 1)."), QStringLiteral("s")});
    if (!parseArguments(parser, arguments, {QStringLiteral("out")})) return kBadInput;
    bool ok = true;
    const int boards = parser.isSet(QStringLiteral("boards")) ? parser.value(QStringLiteral("boards")).toInt(&ok) : 6;
    const auto seed = parser.isSet(QStringLiteral("seed")) ? parser.value(QStringLiteral("seed")).toULongLong(&ok) : 1ull;
    if (!ok || boards < 1 || boards > 60) {
        printError("--boards must be 1..60 and --seed a non-negative integer");
        return kBadInput;
    }
    try {
        const std::filesystem::path folder = outputFolder(parser);
        const core::TriangleMesh mesh = core::calibrationBoards(boards, seed);
        core::LidarMounting truth;
        truth.rotation = Eigen::Vector3d(-1.46, 5.36, -0.45) * (M_PI / 180.0);
        truth.translation = Eigen::Vector3d(14.56, -0.16, 119.67) * 1e-3;
        core::saveRawSweep(core::simulateRawSweep(core::RayCaster(mesh), mesh, core::RawScanSettings{}, truth, seed),
                           folder / "sweep.wraw");
        nlohmann::json boxes = {{"boxes", nlohmann::json::array()}};
        for (const auto& box : core::boxesAroundBoards(mesh, boards))
            boxes["boxes"].push_back({box.low.x(), box.low.y(), box.low.z(), box.high.x(), box.high.y(), box.high.z()});
        core::writeTextAtomically(folder / "boxes.json", boxes.dump(2) + "\n");
        const core::LidarMounting fixed = core::fixGauge(truth);
        core::writeTextAtomically(folder / "truth.json",
                                  nlohmann::json{{"w_deg", {-1.46, 5.36, -0.45}},
                                                 {"t_mm", {14.56, -0.16, 119.67}},
                                                 {"gauge_fixed_w_deg", {fixed.rotation.x() * 180 / M_PI, 0.0, fixed.rotation.z() * 180 / M_PI}},
                                                 {"gauge_fixed_t_mm", {fixed.translation.x() * 1e3, 0.0, fixed.translation.z() * 1e3}}}
                                          .dump(2) + "\n");
    } catch (const core::InputError& error) {
        printError(error.what());
        return kBadInput;
    }
    return kSuccess;
}

}  // namespace wltcl::cli
