#pragma once

#include <cstddef>
#include <optional>
#include <vector>

namespace wltcl::core {

// One scan line the assembler kept: where the platform stood when it began, how many of the
// sensor's samples arrived (returns or not, so a lost packet shows as a short line), and where
// its points start in the assembled cloud (a line's points are contiguous).
struct SweepLine {
    double phi = 0.0;            // radians
    std::size_t samples = 0;
    std::size_t firstPoint = 0;
};

// A stretch of the sweep with lines missing: lost LiDAR packets, or lines dropped because the
// platform left its cruise speed mid-sweep. `missingLines` counts whole lines, a short line
// counting by the share of its samples that never came.
struct CoverageHole {
    double fromPhi = 0.0, toPhi = 0.0;  // radians, the kept lines on either side
    double missingLines = 0.0;
};

// The holes between kept lines `first` and `last` (indices into `lines`, inclusive): gaps in
// platform angle wider than the sweep's usual line step, and lines shorter than the usual line.
// The usual step and line length are the medians of the whole sweep, so a sweep at any speed or
// scan frequency is judged by itself.
std::vector<CoverageHole> coverageHoles(const std::vector<SweepLine>& lines, std::size_t first, std::size_t last);

// The largest hole among the lines that made any of `pointIndices` (indices into the assembled
// cloud), one line either side included: a hole at the edge of an object hides where it ends.
std::optional<CoverageHole> largestHoleAcross(const std::vector<SweepLine>& lines, const std::vector<int>& pointIndices);

}  // namespace wltcl::core
