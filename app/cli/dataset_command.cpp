// wltcl-cli dataset / eval: the synthetic truck benchmark.
#include <nlohmann/json.hpp>

#include <iostream>

#include "cli_command.h"
#include "wltcl/core/common/input_error.h"
#include "wltcl/core/evaluation/dataset.h"

namespace wltcl::cli {
namespace {

// Progress on stderr for long runs, one line per tenth.
class StderrProgress final : public core::Progress {
public:
    void report(double fraction, std::string_view stage) override {
        const int tenth = static_cast<int>(fraction * 10.0);
        if (tenth == lastTenth_) return;
        lastTenth_ = tenth;
        std::cerr << "  " << stage << ": " << tenth * 10 << " %\n";
    }
    bool cancelRequested() const override { return false; }

private:
    int lastTenth_ = -1;
};

bool readUnsigned(const QCommandLineParser& parser, const QString& name, std::uint64_t& value) {
    if (!parser.isSet(name)) return true;
    bool ok = false;
    value = parser.value(name).toULongLong(&ok);
    if (!ok) printError("--" + name.toStdString() + " must be a non-negative integer");
    return ok;
}

nlohmann::json evaluationsToJson(const std::vector<core::TruckEvaluation>& trucks,
                                 const std::map<std::string, core::ClassSummary>& summary) {
    nlohmann::json document;
    for (const auto& [name, s] : summary)
        document["summary"][name] = {
            {"trucks", s.trucks},           {"failures", s.failures},
            {"add_5", s.correct5},          {"add_7", s.correct7},
            {"add_10", s.correct10},        {"mean_error_pct", s.meanError},
            {"sd_error_pct", s.sdError},    {"min_error_pct", s.minError},
            {"median_error_pct", s.medianError}, {"max_error_pct", s.maxError},
            {"mean_runtime_ms", s.meanRuntimeMs}, {"max_runtime_ms", s.maxRuntimeMs},
            {"label_mismatches", s.labelMismatches},
            {"by_label_5", s.labelled5},    {"by_label_7", s.labelled7},
            {"by_label_10", s.labelled10},  {"withheld", s.withheld},
            {"withheld_within_5", s.withheldCorrect},
            {"false_localisations", s.falseLocalisations}};
    for (const auto& t : trucks)
        document["trucks"].push_back({{"id", t.id},
                                      {"size_class", t.sizeClass},
                                      {"located", t.located},
                                      {"uncertain", t.uncertain},
                                      {"reason", t.reason},
                                      {"confidence", t.confidence},
                                      {"add_m", t.score.add},
                                      {"best_add_m", t.score.bestAdd},
                                      {"error_pct", t.score.relativeError},
                                      {"by_label_error_pct", t.score.labelledError},
                                      {"uncertain_by_label_error_pct", t.uncertainScore.labelledError},
                                      {"false_localisation", t.falseLocalisation()},
                                      {"labels_valid", t.score.labelsValid},
                                      {"runtime_ms", t.runtimeMs},
                                      {"points", t.points},
                                      {"far_line_spacing_m", t.farLineSpacing}});
    return document;
}

}  // namespace

int runDataset(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Generate a synthetic truck dataset: procedural trucks scanned by the rotating-LiDAR "
        "model, one vehicle cloud (PCD) and one truth file (JSON) per truck."));
    parser.addOption({QStringLiteral("out"), QStringLiteral("Output folder."), QStringLiteral("dir")});
    parser.addOption({QStringLiteral("count"), QStringLiteral("Number of trucks (default 106)."),
                      QStringLiteral("n")});
    parser.addOption({QStringLiteral("seed"), QStringLiteral("Seed (default 1)."), QStringLiteral("s")});
    parser.addOption({QStringLiteral("variant"),
                      QStringLiteral("standard (default), no-ends (no front/rear faces, uneven "
                                     "density), box (vans), flatbed or empty-bay (a car and a "
                                     "machine; these two must give \"no compartment\")."),
                      QStringLiteral("name")});
    parser.addOption({QStringLiteral("scenes"),
                      QStringLiteral("Also write the raw sweeps in the platform frame to <out>/scenes: "
                                     "yard_empty.pcd for the site set-up, one scene per truck, yard.json; with "
                                     "the wide population, where each truck has a bay of its own, each scene "
                                     "in its own platform frame with its own <id>_yard.json.")});
    parser.addOption({QStringLiteral("population"),
                      QStringLiteral("classic (default: the trucks the locator was designed on) or "
                                     "wide (tall fences and headboards, cabs as high and wide as the "
                                     "fences, up to 8 cargo items, 3-4 m vans, yaw up to 15 deg, "
                                     "sloped bays, a vehicle beside, the scanner anywhere 1-4 m "
                                     "beside either long side)."),
                      QStringLiteral("name")});
    parser.addOption({QStringLiteral("only"),
                      QStringLiteral("Only these trucks of the --count, by index (e.g. 150,197): one "
                                     "truck of a dataset regenerated exactly as it was."),
                      QStringLiteral("list")});
    parser.addOption({QStringLiteral("line-step"),
                      QStringLiteral("Platform degrees between scan lines (default 0.3: 7.5 deg/s at 25 Hz); "
                                     "coarser lines are a faster sweep, for the accuracy against line spacing."),
                      QStringLiteral("deg")});
    if (!parseArguments(parser, arguments, {QStringLiteral("out")})) return kBadInput;
    core::DatasetSettings settings;
    if (parser.isSet(QStringLiteral("population"))) {
        const QString name = parser.value(QStringLiteral("population"));
        if (name != QLatin1String("classic") && name != QLatin1String("wide")) {
            printError("--population must be classic or wide, not '" + name.toStdString() + "'");
            return kBadInput;
        }
        if (name == QLatin1String("wide")) settings.yard.population = core::TruckPopulation::Wide;
    }
    settings.writeScenes = parser.isSet(QStringLiteral("scenes"));
    std::uint64_t count = settings.count;
    if (!readUnsigned(parser, QStringLiteral("count"), count) ||
        !readUnsigned(parser, QStringLiteral("seed"), settings.seed))
        return kBadInput;
    if (count == 0 || count > 100000) {
        printError("--count must be between 1 and 100000");
        return kBadInput;
    }
    settings.count = static_cast<std::size_t>(count);
    if (parser.isSet(QStringLiteral("only"))) {
        for (const QString& item : parser.value(QStringLiteral("only")).split(QLatin1Char(','))) {
            bool ok = false;
            const qulonglong index = item.trimmed().toULongLong(&ok);
            if (!ok || index >= settings.count) {
                printError("--only: '" + item.toStdString() + "' is not a truck index below --count " +
                           std::to_string(settings.count));
                return kBadInput;
            }
            settings.onlyScenes.push_back(static_cast<std::size_t>(index));
        }
    }
    try {
        settings.scanner.phiStepDegrees = numberOption(parser, QStringLiteral("line-step"), settings.scanner.phiStepDegrees, 0.05, 5.0);
        if (parser.isSet(QStringLiteral("variant")))
            settings.variant = core::scanVariantFromString(parser.value(QStringLiteral("variant")).toStdString());
        StderrProgress progress;
        core::writeDataset(outputFolder(parser), settings, progress);
    } catch (const core::InputError& error) {
        printError(error.what());
        return kBadInput;
    } catch (const std::filesystem::filesystem_error& error) {
        printError(error.what());
        return kBadInput;
    }
    return kSuccess;
}

int runEval(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Locate every truck of a dataset folder and print the paper's tables: ADD accuracy at "
        "5/7/10 % of (l+w+h)/3 per class, relative error statistics, failures and runtime."));
    parser.addOption({QStringLiteral("data"), QStringLiteral("Dataset folder."), QStringLiteral("dir")});
    parser.addOption({QStringLiteral("params"), QStringLiteral("Locator parameters (JSON)."),
                      QStringLiteral("file")});
    parser.addOption({QStringLiteral("method"),
                      QStringLiteral("Edge method: cross-section (default) or paper."),
                      QStringLiteral("name")});
    parser.addOption({QStringLiteral("no-optimize"),
                      QStringLiteral("The paper's \"No Optimize\" ablation: the paper's method with "
                                     "fusion and completion off.")});
    parser.addOption({QStringLiteral("output"), QStringLiteral("Also write per-truck results (JSON)."),
                      QStringLiteral("file")});
    parser.addOption({QStringLiteral("clouds"),
                      QStringLiteral("In an independent-scene folder (scene_XXX.json): standard "
                                     "(vehicle_XXX.pcd, default) or no-ends (vehicle_nofr_XXX.pcd)."),
                      QStringLiteral("name")});
    if (!parseArguments(parser, arguments, {QStringLiteral("data")})) return kBadInput;
    try {
        core::SceneCloud clouds = core::SceneCloud::Standard;
        if (parser.isSet(QStringLiteral("clouds"))) {
            const QString name = parser.value(QStringLiteral("clouds"));
            if (name != QLatin1String("standard") && name != QLatin1String("no-ends"))
                throw core::InputError("--clouds must be standard or no-ends, not '" + name.toStdString() + "'");
            if (name == QLatin1String("no-ends")) clouds = core::SceneCloud::NoEnds;
        }
        core::LocatorParameters parameters;
        if (parser.isSet(QStringLiteral("params")))
            parameters = core::loadLocatorParameters(parser.value(QStringLiteral("params")).toStdString());
        if (parser.isSet(QStringLiteral("method"))) {
            const QString method = parser.value(QStringLiteral("method"));
            if (method != QLatin1String("paper") && method != QLatin1String("cross-section"))
                throw core::InputError("--method must be paper or cross-section, not '" +
                                       method.toStdString() + "'");
            parameters.edgeMethod = method == QLatin1String("paper") ? core::EdgeMethod::Paper
                                                                     : core::EdgeMethod::CrossSection;
        }
        if (parser.isSet(QStringLiteral("no-optimize"))) {
            parameters.edgeMethod = core::EdgeMethod::Paper;
            parameters.fusion = parameters.completion = false;
        }
        const auto entries = core::readDataset(parser.value(QStringLiteral("data")).toStdString(), clouds);
        StderrProgress progress;
        const auto trucks = core::evaluateDataset(entries, parameters, progress);
        const auto summary = core::summarise(trucks);
        std::cout << core::formatReport(summary);
        for (const auto& t : trucks)
            if (!t.located)
                std::cout << (t.uncertain ? "uncertain: " : "failed: ") << t.id << " (" << t.sizeClass
                          << "): " << t.reason << '\n';
        for (const auto& t : trucks)
            if (t.falseLocalisation())
                std::cout << "FALSE LOCALISATION: " << t.id << " (" << t.sizeClass << "): "
                          << t.score.labelledError << " % off by label at confidence " << t.confidence << '\n';
        if (parser.isSet(QStringLiteral("output")))
            writeOutput(parser.value(QStringLiteral("output")), evaluationsToJson(trucks, summary).dump(2));
    } catch (const core::InputError& error) {
        printError(error.what());
        return kBadInput;
    }
    return kSuccess;
}

}  // namespace wltcl::cli
