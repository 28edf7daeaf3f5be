#include "wltcl/core/keypoints/edge_selection.h"

#include <algorithm>
#include <cmath>

namespace wltcl::core {
namespace {

bool isDuplicate(const LineSegment& line, const std::vector<LineSegment>& chosen, double limit) {
    for (const auto& other : chosen)
        if (distanceToLine(line.midpoint(), other) < limit) return true;
    return false;
}

// Section 12: l2 is the edge nearest l1; l3 and l4 are ordered so that l1->l2 and l4->l3 are
// parallel sides of the cross-section.
EdgeQuad groupIntoCycle(const std::vector<LineSegment>& chosen) {
    const LineSegment& l1 = chosen[0];
    std::vector<LineSegment> others(chosen.begin() + 1, chosen.end());
    std::stable_sort(others.begin(), others.end(), [&](const LineSegment& a, const LineSegment& b) {
        return distanceToLine(a.midpoint(), l1) < distanceToLine(b.midpoint(), l1);
    });
    EdgeQuad quad{l1, others[0], others[1], others[2]};
    const Eigen::Vector3d v21 = projectOntoLine(quad[1].start, quad[0]) - quad[1].start;
    const Eigen::Vector3d v34 = projectOntoLine(quad[2].start, quad[3]) - quad[2].start;
    if (v21.dot(v34) <= 0.0) std::swap(quad[2], quad[3]);
    return quad;
}

}  // namespace

EdgeSelection selectLongitudinalEdges(std::vector<LineSegment> lines,
                                      const EdgeSelectionSettings& settings) {
    EdgeSelection selection;
    if (lines.empty()) {
        selection.failure = "no line segments found";
        return selection;
    }
    std::stable_sort(lines.begin(), lines.end(), [](const LineSegment& a, const LineSegment& b) {
        return a.length() > b.length();
    });
    const LineSegment& longest = lines.front();
    const Eigen::Vector3d axis = longest.direction();
    const double cosLimit = std::cos(settings.angleDegrees * M_PI / 180.0);

    std::vector<LineSegment> chosen{longest};
    for (std::size_t i = 1; i < lines.size() && chosen.size() < 4; ++i) {
        const LineSegment& line = lines[i];
        if (std::abs(line.direction().dot(axis)) < cosLimit) continue;
        if (distanceToLine(line.midpoint(), longest) > settings.maximumDistance) continue;
        if (isDuplicate(line, chosen, settings.duplicateDistance)) continue;
        chosen.push_back(line);
    }
    if (chosen.size() < 4) {
        selection.failure = "fewer than 4 longitudinal edges found (" +
                            std::to_string(chosen.size()) + " of 4)";
        return selection;
    }
    for (auto& line : chosen)
        if (line.direction().dot(axis) < 0.0) line.reverse();
    selection.edges = groupIntoCycle(chosen);
    return selection;
}

}  // namespace wltcl::core
