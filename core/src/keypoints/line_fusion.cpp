#include "wltcl/core/keypoints/line_fusion.h"

#include <algorithm>
#include <cmath>

namespace wltcl::core {
namespace {

struct FusionLine {
    LineSegment segment;
    int bin = 0;
    double originDistance = 0.0;  // d_L: origin to the infinite line
    bool used = false;

    void refresh() {
        const Eigen::Vector3d u = segment.direction();
        bin = latitudeBin(u);
        originDistance = u.cross(segment.midpoint()).norm();
    }
};

// The two farthest-apart of the four endpoints, projected onto the line of `into`.
LineSegment spanOf(const LineSegment& into, const LineSegment& other) {
    const Eigen::Vector3d candidates[4] = {into.start, into.end, other.start, other.end};
    double best = -1.0;
    int a = 0, b = 1;
    for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j) {
            const double d = (candidates[i] - candidates[j]).squaredNorm();
            if (d > best) {
                best = d;
                a = i;
                b = j;
            }
        }
    LineSegment span{projectOntoLine(candidates[a], into), projectOntoLine(candidates[b], into)};
    if (span.direction().dot(into.direction()) < 0.0) span.reverse();
    return span;
}

bool fusePass(std::vector<FusionLine>& lines, double planeScale, const LineFusionSettings& settings) {
    bool changed = false;
    const double perpendicularLimit = settings.perpendicularFactor * planeScale;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        if (lines[i].used) continue;
        // Only shorter lines join, so the fused line keeps the direction of the longest piece.
        for (std::size_t j = i + 1; j < lines.size(); ++j) {
            if (lines[j].used) continue;
            const int binGap = std::abs(lines[i].bin - lines[j].bin);
            if (binGap > (settings.searchAdjacentBins ? 1 : 0)) continue;
            if (std::abs(lines[i].originDistance - lines[j].originDistance) / settings.magnitude >=
                settings.distanceRatio)
                continue;
            if (distanceToLine(lines[j].segment.start, lines[i].segment) >= perpendicularLimit ||
                distanceToLine(lines[j].segment.end, lines[i].segment) >= perpendicularLimit)
                continue;
            lines[i].segment = spanOf(lines[i].segment, lines[j].segment);
            lines[i].refresh();
            lines[j].used = true;
            changed = true;
        }
    }
    return changed;
}

}  // namespace

int latitudeBin(const Eigen::Vector3d& direction) {
    const double latitude = std::asin(std::min(1.0, std::abs(direction.z()))) * 180.0 / M_PI;
    return std::min(static_cast<int>(latitude / 6.0), 14);
}

std::vector<LineSegment> fuseInPlaneLines(std::vector<LineSegment> input, double planeScale,
                                          const LineFusionSettings& settings) {
    std::stable_sort(input.begin(), input.end(), [](const LineSegment& a, const LineSegment& b) {
        return a.length() > b.length();
    });
    std::vector<FusionLine> lines(input.size());
    for (std::size_t i = 0; i < input.size(); ++i) {
        lines[i].segment = input[i];
        lines[i].refresh();
    }
    while (fusePass(lines, planeScale, settings)) {
    }
    std::vector<LineSegment> fused;
    for (const auto& line : lines)
        if (!line.used) fused.push_back(line.segment);
    std::stable_sort(fused.begin(), fused.end(), [](const LineSegment& a, const LineSegment& b) {
        return a.length() > b.length();
    });
    return fused;
}

}  // namespace wltcl::core
