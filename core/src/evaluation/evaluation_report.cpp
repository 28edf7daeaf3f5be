#include "wltcl/core/evaluation/evaluation_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "wltcl/core/line_detection/region_merging.h"

namespace wltcl::core {
namespace {

double truncateToHundredths(double fraction) { return std::floor(100.0 * fraction + 1e-9) / 100.0; }

ClassSummary summariseGroup(const std::vector<const TruckEvaluation*>& group) {
    ClassSummary s;
    s.trucks = group.size();
    if (group.empty()) return s;
    std::size_t c5 = 0, c7 = 0, c10 = 0, l5 = 0, l7 = 0, l10 = 0;
    std::vector<double> errors;
    double runtime = 0.0, points = 0.0;
    for (const auto* truck : group) {
        runtime += truck->runtimeMs;
        s.maxRuntimeMs = std::max(s.maxRuntimeMs, truck->runtimeMs);
        points += static_cast<double>(truck->points);
        if (truck->uncertain) {
            ++s.withheld;
            s.withheldCorrect += truck->uncertainScore.correctByLabelAt(0.05);
        }
        if (!truck->located) {
            ++s.failures;
            continue;
        }
        s.falseLocalisations += truck->falseLocalisation();
        l5 += truck->score.correctByLabelAt(0.05);
        l7 += truck->score.correctByLabelAt(0.07);
        l10 += truck->score.correctByLabelAt(0.10);
        c5 += truck->score.correctAt(0.05);
        c7 += truck->score.correctAt(0.07);
        c10 += truck->score.correctAt(0.10);
        if (std::abs(truck->score.add - truck->score.bestAdd) > 1e-6) ++s.labelMismatches;
        errors.push_back(truck->score.relativeError);
    }
    const double n = static_cast<double>(group.size());
    s.correct5 = truncateToHundredths(c5 / n);
    s.correct7 = truncateToHundredths(c7 / n);
    s.correct10 = truncateToHundredths(c10 / n);
    s.labelled5 = truncateToHundredths(l5 / n);
    s.labelled7 = truncateToHundredths(l7 / n);
    s.labelled10 = truncateToHundredths(l10 / n);
    s.meanRuntimeMs = runtime / n;
    s.meanPoints = points / n;
    if (!errors.empty()) {
        double sum = 0.0;
        for (double e : errors) sum += e;
        s.meanError = sum / errors.size();
        double squares = 0.0;
        for (double e : errors) squares += (e - s.meanError) * (e - s.meanError);
        s.sdError = errors.size() > 1 ? std::sqrt(squares / (errors.size() - 1)) : 0.0;
        s.minError = *std::min_element(errors.begin(), errors.end());
        s.maxError = *std::max_element(errors.begin(), errors.end());
        s.medianError = median(errors);
    }
    return s;
}

}  // namespace

std::map<std::string, ClassSummary> summarise(const std::vector<TruckEvaluation>& trucks) {
    std::map<std::string, std::vector<const TruckEvaluation*>> groups;
    for (const auto& truck : trucks) {
        groups[truck.sizeClass].push_back(&truck);
        if (truck.expectsCompartment) groups["all"].push_back(&truck);
    }
    std::map<std::string, ClassSummary> summary;
    for (const auto& [name, group] : groups) summary[name] = summariseGroup(group);
    return summary;
}

std::string formatReport(const std::map<std::string, ClassSummary>& summary) {
    std::ostringstream out;
    char line[512];
    out << "| size | trucks | ADD 5 % | ADD 7 % | ADD 10 % | failures | mean e % | SD | min | median | max | runtime ms (mean / max) | points (mean) |\n"
           "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    // "none": flatbeds and empty bays, where every result but "no compartment" is false.
    static const char* const kGroups[] = {"large", "medium", "small", "van", "none", "all"};
    for (const char* name : kGroups) {
        const auto found = summary.find(name);
        if (found == summary.end()) continue;
        const ClassSummary& s = found->second;
        std::snprintf(line, sizeof line,
                      "| %s | %zu | %.2f | %.2f | %.2f | %zu | %.2f | %.2f | %.2f | %.2f | %.2f | %.0f / %.0f | %.0f |\n",
                      name, s.trucks, s.correct5, s.correct7, s.correct10, s.failures, s.meanError,
                      s.sdError, s.minError, s.medianError, s.maxError, s.meanRuntimeMs,
                      s.maxRuntimeMs, s.meanPoints);
        out << line;
    }
    out << "\n| size | trucks | by label 5 % | 7 % | 10 % | withheld (of them within 5 %) | other failures | false localisations |\n"
           "|---|---|---|---|---|---|---|---|\n";
    for (const char* name : kGroups) {
        const auto found = summary.find(name);
        if (found == summary.end()) continue;
        const ClassSummary& s = found->second;
        std::snprintf(line, sizeof line, "| %s | %zu | %.2f | %.2f | %.2f | %zu (%zu) | %zu | %zu |\n", name,
                      s.trucks, s.labelled5, s.labelled7, s.labelled10, s.withheld, s.withheldCorrect,
                      s.failures - s.withheld, s.falseLocalisations);
        out << line;
    }
    return out.str();
}

}  // namespace wltcl::core
