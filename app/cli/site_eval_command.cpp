// wltcl-cli eval-site: the commissioning benchmark of issue 13 on simulated sites.
#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>

#include "cli_command.h"
#include "wltcl/core/common/input_error.h"
#include "wltcl/core/evaluation/site_evaluation.h"

namespace wltcl::cli {
namespace {

std::uint64_t readCount(const QCommandLineParser& parser, const QString& name, std::uint64_t fallback,
                        std::uint64_t highest) {
    if (!parser.isSet(name)) return fallback;
    bool ok = false;
    const std::uint64_t value = parser.value(name).toULongLong(&ok);
    if (!ok || value > highest)
        throw core::InputError("--" + name.toStdString() + " must be an integer from 0 to " + std::to_string(highest));
    return value;
}

nlohmann::json boardToJson(const core::BoardEvaluation& board) {
    return {{"fitted", board.fitted},     {"refusal", board.refusal},     {"board_points", board.boardPoints},
            {"points", board.points},
            {"spacing_m", board.spacing}, {"error_m", board.error}, {"error_along_sight_m", board.errorAlongSight},       {"sigma_m", board.sigma},
            {"stray_reflector", board.stray}, {"stray_points", board.strayPoints}, {"warned", board.warned},
            {"within_target", core::boardWithinTarget(board)}};
}

nlohmann::json siteToJson(const core::SiteEvaluation& site) {
    nlohmann::json document = {{"seed", site.seed},           {"built", site.built},
                               {"board_radius_m", site.boardRadius}, {"board_thickness_m", site.boardThickness},
                               {"board_edge_reflective", site.boardEdgeReflective},
                               {"refusal", site.refusal},     {"warnings", site.warnings},
                               {"length_error_m", site.lengthError}, {"width_error_m", site.widthError}};
    for (const auto& board : site.boards) document["boards"].push_back(boardToJson(board));
    if (site.endToEnd)
        document["end_to_end"] = {{"located_through_site", site.locatedThroughSite},
                                  {"by_label_error_pct_through_site", site.throughSite.labelledError},
                                  {"located_through_truth", site.locatedThroughTruth},
                                  {"by_label_error_pct_through_truth", site.throughTruth.labelledError}};
    return document;
}

void printSummary(const core::SiteEvaluationSummary& s) {
    auto share = [](std::size_t part, std::size_t whole) {
        char text[48];
        std::snprintf(text, sizeof text, "%zu / %zu", part, whole);
        return std::string(text);
    };
    std::cout << "| measure | result |\n|---|---|\n"
              << "| sites refused | " << share(s.refused, s.sites) << " |\n"
              << "| refused with >= 10 points on every board | " << s.refusedWithTenPoints << " |\n"
              << "| boards with >= 100 points within 1 cm | " << share(s.denseWithinCentimetre, s.denseBoards)
              << " (worst " << 100.0 * s.maximumDenseError << " cm) |\n"
              << "| boards with 10-99 points within max(spacing/2, 2 cm) | "
              << share(s.sparseWithinTarget, s.sparseBoards) << " (worst " << 100.0 * s.maximumSparseError
              << " cm) |\n"
              << "| boards off by more than 3 sigma | " << share(s.beyondThreeSigma, s.denseBoards + s.sparseBoards)
              << " |\n"
              << "| boards with a stray reflector: right or refused | " << share(s.strayRight, s.strayBoards) << " |\n";
    if (s.endToEnd > 0)
        std::cout << "| end to end, by label at 5 %: through the site / through the true frame | "
                  << s.correct5ThroughSite << " / " << s.correct5ThroughTruth << " (" << s.endToEnd << " trucks) |\n";
}

void printProblems(const core::SiteEvaluation& site) {
    if (!site.built) std::cout << "site " << site.seed << " refused: " << site.refusal << '\n';
    for (std::size_t i = 0; i < 4; ++i) {
        const auto& b = site.boards[i];
        if (!b.fitted || (core::boardWithinTarget(b) && b.error <= 3.0 * b.sigma)) continue;
        std::printf("site %llu P%zu: %zu points, error %.1f mm, sigma %.1f mm, spacing %.1f mm%s\n",
                    static_cast<unsigned long long>(site.seed), i + 1, b.points, 1000 * b.error, 1000 * b.sigma,
                    1000 * b.spacing, b.stray ? ", stray reflector in the box" : "");
    }
}

}  // namespace

int runSiteEval(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Commission simulated sites as an engineer would (the wide bay of issue 11: 15-18 x 4-5 m, "
        "boards of 0.15-0.20 m radius, the scanner 1-4 m beside a long side; the standard sweep plus "
        "a 0.1 x 0.1 deg sweep within 1 m of each board; boxes dragged around the boards) and score "
        "every board's centre and its stated sigma against the truth."));
    parser.addOption({QStringLiteral("count"), QStringLiteral("Number of sites (default 49)."), QStringLiteral("n")});
    parser.addOption({QStringLiteral("seed"), QStringLiteral("First site's seed (default 1)."), QStringLiteral("s")});
    parser.addOption({QStringLiteral("stray-share"),
                      QStringLiteral("Share of boxes with a stray reflective tape or sign (default 0)."),
                      QStringLiteral("fraction")});
    parser.addOption({QStringLiteral("no-detail"), QStringLiteral("Only the standard sweep, no board detail sweeps.")});
    parser.addOption({QStringLiteral("end-to-end"),
                      QStringLiteral("Also park a truck in each bay and locate it through the measured site and "
                                     "through the true frame.")});
    parser.addOption({QStringLiteral("output"), QStringLiteral("Also write per-board results (JSON)."),
                      QStringLiteral("file")});
    parser.addOption({QStringLiteral("out"),
                      QStringLiteral("Also write each site's sweep (site_<seed>.pcd) and its boxes and true centres "
                                     "(site_<seed>.json) to this folder."),
                      QStringLiteral("dir")});
    if (!parseArguments(parser, arguments, {})) return kBadInput;
    try {
        const std::uint64_t count = readCount(parser, QStringLiteral("count"), 49, 10000);
        const std::uint64_t seed = readCount(parser, QStringLiteral("seed"), 1, 1ull << 40);
        core::SiteEvaluationSettings settings;
        settings.survey.detailSweeps = !parser.isSet(QStringLiteral("no-detail"));
        settings.endToEnd = parser.isSet(QStringLiteral("end-to-end"));
        if (parser.isSet(QStringLiteral("out"))) settings.writeFolder = outputFolder(parser);
        settings.survey.strayShare = numberOption(parser, QStringLiteral("stray-share"), settings.survey.strayShare, 0.0, 1.0);
        std::vector<core::SiteEvaluation> sites;
        for (std::uint64_t i = 0; i < count; ++i) {
            sites.push_back(core::evaluateSite(seed + i, settings));
            printProblems(sites.back());
        }
        printSummary(core::summariseSites(sites));
        if (parser.isSet(QStringLiteral("output"))) {
            nlohmann::json document;
            for (const auto& site : sites) document["sites"].push_back(siteToJson(site));
            writeOutput(parser.value(QStringLiteral("output")), document.dump(2));
        }
    } catch (const core::InputError& error) {
        printError(error.what());
        return kBadInput;
    }
    return kSuccess;
}

}  // namespace wltcl::cli
