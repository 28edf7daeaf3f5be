#include "wltcl/core/measurement/sweep_coverage.h"

#include <algorithm>
#include <cmath>

#include "wltcl/core/common/quantile.h"

namespace wltcl::core {
namespace {

// A step this much longer than the usual one is a missing line, not the platform's speed
// wandering within the assembler's tolerance (5 %).
constexpr double kStepTolerance = 0.5;
// A line this much shorter than the usual one lost samples; a few samples either way are the
// sensor's line boundaries falling between packets.
constexpr double kShortLineShare = 0.97;

double usualStep(const std::vector<SweepLine>& lines) {
    std::vector<double> steps;
    steps.reserve(lines.size());
    for (std::size_t i = 1; i < lines.size(); ++i) steps.push_back(std::abs(lines[i].phi - lines[i - 1].phi));
    return steps.empty() ? 0.0 : quantile(steps, 0.5);
}

double usualSamples(const std::vector<SweepLine>& lines) {
    std::vector<double> samples;
    samples.reserve(lines.size());
    for (const SweepLine& line : lines) samples.push_back(static_cast<double>(line.samples));
    return samples.empty() ? 0.0 : quantile(samples, 0.5);
}

// What one line lacks, in lines: the share of its samples that never came.
double shortfall(const SweepLine& line, double usual) {
    const double share = usual > 0.0 ? static_cast<double>(line.samples) / usual : 1.0;
    return share < kShortLineShare ? 1.0 - share : 0.0;
}

}  // namespace

std::vector<CoverageHole> coverageHoles(const std::vector<SweepLine>& lines, std::size_t first, std::size_t last) {
    std::vector<CoverageHole> holes;
    if (lines.size() < 3 || first > last || last >= lines.size()) return holes;
    const double step = usualStep(lines), samples = usualSamples(lines);
    std::optional<CoverageHole> open;
    const auto close = [&] {
        if (open) holes.push_back(*open);
        open.reset();
    };
    for (std::size_t i = first; i <= last; ++i) {
        // Lines missing before line i, then what line i itself lacks.
        double missing = 0.0;
        if (i > first && step > 0.0) {
            const double gap = std::abs(lines[i].phi - lines[i - 1].phi) / step;
            if (gap > 1.0 + kStepTolerance) missing += std::round(gap) - 1.0;
        }
        missing += shortfall(lines[i], samples);
        if (missing == 0.0) {
            close();
            continue;
        }
        if (!open) open = CoverageHole{lines[i > first ? i - 1 : i].phi, lines[i].phi, 0.0};
        open->toPhi = lines[i].phi;
        open->missingLines += missing;
    }
    close();
    return holes;
}

std::optional<CoverageHole> largestHoleAcross(const std::vector<SweepLine>& lines, const std::vector<int>& pointIndices) {
    if (lines.empty() || pointIndices.empty()) return std::nullopt;
    const auto [lowest, highest] = std::minmax_element(pointIndices.begin(), pointIndices.end());
    const auto lineOf = [&](int point) {
        const auto after = std::upper_bound(lines.begin(), lines.end(), static_cast<std::size_t>(point),
                                            [](std::size_t p, const SweepLine& line) { return p < line.firstPoint; });
        return static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, std::distance(lines.begin(), after) - 1));
    };
    const std::size_t lowestLine = lineOf(*lowest);
    const std::size_t first = lowestLine > 0 ? lowestLine - 1 : 0;
    const std::size_t last = std::min(lines.size() - 1, lineOf(*highest) + 1);
    std::optional<CoverageHole> largest;
    for (const CoverageHole& hole : coverageHoles(lines, first, last))
        if (!largest || hole.missingLines > largest->missingLines) largest = hole;
    return largest;
}

}  // namespace wltcl::core
