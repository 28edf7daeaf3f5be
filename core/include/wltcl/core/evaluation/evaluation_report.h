#pragma once

#include <map>
#include <string>
#include <vector>

#include "wltcl/core/evaluation/add_metric.h"

namespace wltcl::core {

// One evaluated truck.
struct TruckEvaluation {
    std::string id;
    std::string sizeClass;   // small, medium, large, van
    bool located = false;    // status ok: handed to the robot
    bool uncertain = false;  // a box was found but withheld as uncertain
    std::string reason;      // why locating failed or was withheld
    double confidence = 0.0;
    bool expectsCompartment = true;  // false: only "no compartment" is right
    AddScore uncertainScore; // what the withheld box would have scored
    AddScore score;          // meaningful when located
    double runtimeMs = 0.0;  // loaded cloud to result
    std::size_t points = 0;
    double farLineSpacing = 0.0;  // metres between scan lines at the farthest corner; 0 = not known

    // Handed to the robot but more than 10 % off by label: it would load into the wrong place.
    bool falseLocalisation() const {
        return located && (!expectsCompartment || !score.correctByLabelAt(0.10));
    }
};

struct ClassSummary {
    std::size_t trucks = 0;
    std::size_t failures = 0;
    double correct5 = 0.0, correct7 = 0.0, correct10 = 0.0;  // fractions, truncated to 0.01
    double meanError = 0.0, sdError = 0.0, minError = 0.0, medianError = 0.0, maxError = 0.0;
    double meanRuntimeMs = 0.0, maxRuntimeMs = 0.0;
    double meanPoints = 0.0;
    std::size_t labelMismatches = 0;  // label-matched ADD differs from the permissive bound
    double labelled5 = 0.0, labelled7 = 0.0, labelled10 = 0.0;  // correct by the locator's labels
    std::size_t withheld = 0;            // uncertain: a box found but not handed on
    std::size_t withheldCorrect = 0;     // of those, within 5 % by label (withheld needlessly)
    std::size_t falseLocalisations = 0;  // ok, but more than 10 % off by label
};

// Summaries per class ("small", "medium", "large") and "all", as the paper's tables report
// them: failures count as incorrect and are left out of the error statistics.
std::map<std::string, ClassSummary> summarise(const std::vector<TruckEvaluation>& trucks);

// The paper's tables for our data, as Markdown, then the by-label table with withheld results
// and false localisations.
std::string formatReport(const std::map<std::string, ClassSummary>& summary);

}  // namespace wltcl::core
