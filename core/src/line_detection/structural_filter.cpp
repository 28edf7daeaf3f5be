#include "wltcl/core/line_detection/structural_filter.h"

#include <algorithm>
#include <cmath>

namespace wltcl::core {
namespace {

const double kParallelCos = std::cos(12.5 * M_PI / 180.0);
const double kNewClusterCos = std::cos(30.0 * M_PI / 180.0);
const double kOrthogonalCos = std::cos(77.5 * M_PI / 180.0);

// Section 9.1: the two first direction clusters must carry enough of the line length.
bool isStructuralPlane(const PlaneLines& plane, double globalScale) {
    std::vector<const LineSegment*> lines;
    double total = 0.0;
    for (const auto& contour : plane.contours)
        for (const auto& line : contour) {
            lines.push_back(&line);
            total += line.length();
        }
    std::stable_sort(lines.begin(), lines.end(), [](const LineSegment* a, const LineSegment* b) {
        return a->length() > b->length();
    });
    std::vector<Eigen::Vector3d> directions;
    std::vector<double> lengths;
    for (const LineSegment* line : lines) {
        const Eigen::Vector3d u = line->direction();
        bool joined = false;
        double smallest = 1.0;
        for (std::size_t c = 0; c < directions.size() && !joined; ++c) {
            const double cosine = std::abs(u.dot(directions[c]));
            if (cosine > kParallelCos) {
                lengths[c] += line->length();
                joined = true;
            }
            smallest = std::min(smallest, cosine);
        }
        if (!joined && (directions.empty() || smallest < kNewClusterCos)) {
            directions.push_back(u);
            lengths.push_back(line->length());
        }
    }
    if (directions.size() < 2) return true;
    const double dominant = lengths[0] + lengths[1];
    return dominant >= 0.3 * total && dominant >= 60.0 * globalScale;
}

// Section 9.2: keeps lines by length, with a bar that rises as the contour gets less regular.
std::vector<LineSegment> keepStructuralLines(const std::vector<LineSegment>& contour, double bar) {
    std::vector<std::uint8_t> structural(contour.size(), 0);
    double total = 0.0;
    for (const auto& line : contour) total += line.length();
    for (std::size_t n = 0; n + 1 < contour.size(); ++n) {
        const double cosine = std::abs(contour[n].direction().dot(contour[n + 1].direction()));
        if (cosine > kParallelCos || cosine < kOrthogonalCos) structural[n] = structural[n + 1] = 1;
    }
    double structuralLength = 0.0;
    for (std::size_t n = 0; n < contour.size(); ++n)
        if (structural[n]) structuralLength += contour[n].length();
    const double ratio = total > 0.0 ? structuralLength / total : 0.0;
    const double structuralBar = ratio >= 0.75 ? bar : ratio >= 0.5 ? 2.0 * bar : 4.0 * bar;

    std::vector<LineSegment> kept;
    for (std::size_t n = 0; n < contour.size(); ++n) {
        const double length = contour[n].length();
        if (length > (structural[n] ? structuralBar : 4.0 * bar)) kept.push_back(contour[n]);
    }
    return kept;
}

}  // namespace

void removeStructuralOutliers(std::vector<PlaneLines>& planes, double globalScale) {
    std::vector<PlaneLines> kept;
    for (auto& plane : planes) {
        if (!isStructuralPlane(plane, globalScale)) continue;
        const double bar = 10.0 * std::max(globalScale, plane.cellSize);
        std::vector<std::vector<LineSegment>> contours;
        for (const auto& contour : plane.contours) {
            auto lines = keepStructuralLines(contour, bar);
            if (!lines.empty()) contours.push_back(std::move(lines));
        }
        if (contours.empty()) continue;
        plane.contours = std::move(contours);
        kept.push_back(std::move(plane));
    }
    planes = std::move(kept);
}

}  // namespace wltcl::core
