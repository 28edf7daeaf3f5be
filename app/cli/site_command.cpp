// wltcl-cli site: commission a loading bay from a scene sweep and the four reflector boxes.
#include <nlohmann/json.hpp>

#include <iostream>

#include <cmath>

#include "cli_command.h"
#include "wltcl/core/common/input_error.h"
#include "wltcl/core/io/cloud_io.h"
#include "wltcl/core/world_frame/site_setup.h"

namespace wltcl::cli {
namespace {

std::array<double, 6> parseBox(const QString& text, int board) {
    const QStringList parts = text.split(QLatin1Char(','));
    std::array<double, 6> box{};
    bool ok = parts.size() == 6;
    for (int i = 0; ok && i < 6; ++i) {
        box[static_cast<std::size_t>(i)] = parts[i].trimmed().toDouble(&ok);
        ok = ok && std::isfinite(box[static_cast<std::size_t>(i)]);
    }
    if (!ok)
        throw core::InputError("--reflector-box " + std::to_string(board) + " ('" + text.toStdString() +
                               "'): expected six numbers x0,y0,z0,x1,y1,z1 in metres");
    return box;
}

// What the engineer checks before trusting the site: per board how many points it rests on and
// how sure its centre is, and how well the four make a rectangle.
nlohmann::json siteReport(const core::SiteSetupResult& result, const std::string& path) {
    nlohmann::json report = {{"site_file", path}, {"warnings", result.site.warnings}};
    for (std::size_t i = 0; i < 4; ++i) {
        const core::ReflectorFit& fit = result.fits[i];
        report["boards"].push_back({{"name", "P" + std::to_string(i + 1)},
                                    {"centre", {fit.centre.x(), fit.centre.y(), fit.centre.z()}},
                                    {"points", fit.pointCount},
                                    {"sigma_m", fit.uncertainty},
                                    {"spacing_m", fit.spacing},
                                    {"rim_residual_m", fit.residual},
                                    {"intensity_threshold", fit.threshold},
                                    {"warnings", fit.warnings}});
    }
    const core::WorldFrame& frame = result.frame;
    report["parking_area"] = {{"length_m", frame.parkingLength},
                              {"width_m", frame.parkingWidth},
                              {"sides_m", frame.sides},
                              {"diagonals_m", frame.diagonals},
                              {"diagonal_difference_m", frame.diagonalDifference},
                              {"diagonal_allowance_m", frame.diagonalAllowance},
                              {"corner_angles_deg", frame.cornerAngles},
                              {"planarity_rms_m", frame.planarityRms}};
    return report;
}

}  // namespace

int runSite(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Build the site file from a scene sweep (platform frame, parking area empty) and one box "
        "per reflective board, given four times in the order P1 (origin), P2 (along the length), "
        "P3 (far corner), P4 (along the width)."));
    parser.addOption({QStringLiteral("cloud"),
                      QStringLiteral("Scene cloud (.pcd or .ply); repeat it to accumulate several sweeps."),
                      QStringLiteral("file")});
    parser.addOption({QStringLiteral("reflector-box"), QStringLiteral("x0,y0,z0,x1,y1,z1 of one board (4 times)."),
                      QStringLiteral("box")});
    parser.addOption({QStringLiteral("intensity-threshold"),
                      QStringLiteral("RSSI of board points (default: from each box's histogram)."),
                      QStringLiteral("rssi")});
    parser.addOption({QStringLiteral("radius"), QStringLiteral("Board radius in metres (default 0.2)."),
                      QStringLiteral("m")});
    parser.addOption({QStringLiteral("zmin"), QStringLiteral("Crop floor above the ground (default 0.3)."),
                      QStringLiteral("m")});
    parser.addOption({QStringLiteral("zmax"), QStringLiteral("Crop ceiling (default 4.0)."), QStringLiteral("m")});
    parser.addOption({QStringLiteral("calibration-id"), QStringLiteral("Calibration the sweep was made with."),
                      QStringLiteral("id")});
    parser.addOption({QStringLiteral("output"),
                      QStringLiteral("Write the site file here and print a report (JSON): each board's points, "
                                     "centre and sigma, the parking area's sides, diagonals and angles. Without "
                                     "it the site file itself goes to stdout."),
                      QStringLiteral("file")});
    if (!parseArguments(parser, arguments, {QStringLiteral("cloud"), QStringLiteral("reflector-box")}))
        return kBadInput;
    try {
        const QStringList boxes = parser.values(QStringLiteral("reflector-box"));
        if (boxes.size() != 4)
            throw core::InputError("--reflector-box must be given 4 times (P1..P4), got " +
                                   std::to_string(boxes.size()));
        // Boards on the ground are seen at grazing incidence; accumulating sweeps adds points.
        core::LoadedCloud loaded = core::loadCloud(parser.values(QStringLiteral("cloud")).constFirst().toStdString());
        for (const QString& more : parser.values(QStringLiteral("cloud")).mid(1)) *loaded.cloud += *core::loadCloud(more.toStdString()).cloud;
        core::SiteSetupRequest request;
        request.fit.intensityThreshold = numberOption(parser, QStringLiteral("intensity-threshold"), 0.0);
        request.fit.nominalRadius = numberOption(parser, QStringLiteral("radius"), request.fit.nominalRadius);
        for (int i = 0; i < 4; ++i) {
            const auto box = parseBox(boxes[i], i + 1);
            request.boards[static_cast<std::size_t>(i)] =
                core::SelectionRegion::box({box[0], box[1], box[2]}, {box[3], box[4], box[5]});
        }
        request.cropLowest = numberOption(parser, QStringLiteral("zmin"), 0.3);
        request.cropHighest = numberOption(parser, QStringLiteral("zmax"), 4.0);
        if (parser.isSet(QStringLiteral("calibration-id")))
            request.calibrationId = parser.value(QStringLiteral("calibration-id")).toStdString();
        const core::SiteSetupResult result = core::setUpSite(*loaded.cloud, request);
        for (const auto& warning : result.site.warnings) std::cerr << "wltcl-cli: warning: " << warning << '\n';
        if (parser.isSet(QStringLiteral("output"))) {
            const std::string path = parser.value(QStringLiteral("output")).toStdString();
            core::saveSite(result.site, path);
            std::cout << siteReport(result, path).dump(2) << '\n';
        } else {
            std::cout << core::siteToJson(result.site) << '\n';  // the site file itself, for a pipe
        }
    } catch (const core::InputError& error) {
        printError(error.what());
        return kBadInput;
    }
    return kSuccess;
}

}  // namespace wltcl::cli
