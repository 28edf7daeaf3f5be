#include "wltcl/core/keypoints/contour_completion.h"

#include <algorithm>

namespace wltcl::core {
namespace {

void extendTo(LineSegment& line, const LineSegment& reference) {
    const Eigen::Vector3d u = line.direction();
    const Eigen::Vector3d origin = line.start;
    const double length = line.length();
    const double first = (reference.start - origin).dot(u);
    const double last = (reference.end - origin).dot(u);
    line.start = origin + std::min(0.0, first) * u;
    line.end = origin + std::max(length, last) * u;
}

void snapToCommonEnds(EdgeQuad& edges) {
    const Eigen::Vector3d axis = edges[0].direction();
    double front = 1e300;
    double rear = -1e300;
    for (const auto& line : edges) {
        front = std::min(front, line.start.dot(axis));
        rear = std::max(rear, line.end.dot(axis));
    }
    for (auto& line : edges) {
        const Eigen::Vector3d u = line.direction();
        const double cosine = u.dot(axis);
        line.start += (front - line.start.dot(axis)) / cosine * u;
        line.end += (rear - line.end.dot(axis)) / cosine * u;
    }
}

}  // namespace

EdgeQuad completeContour(EdgeQuad edges, bool snapEnds) {
    for (std::size_t j = 1; j < edges.size(); ++j) extendTo(edges[j], edges[j - 1]);
    if (snapEnds) snapToCommonEnds(edges);
    return edges;
}

}  // namespace wltcl::core
