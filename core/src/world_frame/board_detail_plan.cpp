#include "wltcl/core/world_frame/board_detail_plan.h"

#include <algorithm>
#include <cmath>

#include "wltcl/core/common/input_error.h"

namespace wltcl::core {
namespace {

constexpr double kDegrees = M_PI / 180.0;
constexpr double kSearchStep = 0.05;  // degrees

// Signed distance of p from the scan plane at platform angle phi (degrees).
double offPlane(const Eigen::Vector3d& p, double phi, const LidarMounting& mounting) {
    const Eigen::Vector3d normal = mounting.rotationMatrix().col(2);
    return normal.dot(platformRotation(phi * kDegrees).transpose() * p - mounting.translation);
}

// The platform angles in [0, 180) whose plane passes through p; normally one.
std::vector<double> anglesThrough(const Eigen::Vector3d& p, const LidarMounting& mounting) {
    std::vector<double> angles;
    double previous = offPlane(p, 0.0, mounting);
    for (double phi = kSearchStep; phi <= 180.0 + 1e-9; phi += kSearchStep) {
        const double current = offPlane(p, phi, mounting);
        if ((previous <= 0.0) != (current <= 0.0)) {
            double low = phi - kSearchStep, high = phi;  // bisect the crossing
            for (int i = 0; i < 30; ++i) {
                const double middle = 0.5 * (low + high);
                ((offPlane(p, low, mounting) <= 0.0) == (offPlane(p, middle, mounting) <= 0.0) ? low : high) = middle;
            }
            angles.push_back(0.5 * (low + high));
        }
        previous = current;
    }
    if (angles.empty()) angles.push_back(0.0);  // the plane at 0 deg and at 180 deg is the same one
    return angles;
}

std::vector<PlatformWindow> windowsOf(const Eigen::AlignedBox3d& box, const LidarMounting& mounting, double margin) {
    std::vector<double> angles;
    for (int corner = 0; corner < 8; ++corner)
        for (const double angle : anglesThrough(box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner)), mounting))
            angles.push_back(angle);
    std::sort(angles.begin(), angles.end());
    // A box seen near 0/180 deg has angles at both ends: split at the widest gap.
    std::size_t widest = 0;
    double gap = 180.0 - angles.back() + angles.front();
    for (std::size_t i = 1; i < angles.size(); ++i)
        if (angles[i] - angles[i - 1] > gap) {
            gap = angles[i] - angles[i - 1];
            widest = i;
        }
    if (widest == 0) return {{std::max(0.0, angles.front() - margin), std::min(180.0, angles.back() + margin)}};
    return {{0.0, std::min(180.0, angles[widest - 1] + margin)}, {std::max(0.0, angles[widest] - margin), 180.0}};
}

}  // namespace

std::vector<PlatformWindow> boardDetailWindows(const std::vector<Eigen::AlignedBox3d>& boxes, const LidarMounting& mounting,
                                               double marginDegrees) {
    std::vector<PlatformWindow> windows;
    for (const auto& box : boxes) {
        if (box.isEmpty()) throw InputError("a board box is empty (its low corner is above its high corner)");
        if (box.contains(Eigen::Vector3d::Zero()))
            throw InputError("a board box holds the scanner itself; draw it around the board on the ground");
        for (const auto& window : windowsOf(box, mounting, marginDegrees)) windows.push_back(window);
    }
    std::sort(windows.begin(), windows.end(),
              [](const PlatformWindow& a, const PlatformWindow& b) { return a.startDegrees < b.startDegrees; });
    std::vector<PlatformWindow> merged;
    for (const auto& window : windows) {
        if (!merged.empty() && window.startDegrees <= merged.back().endDegrees)
            merged.back().endDegrees = std::max(merged.back().endDegrees, window.endDegrees);
        else
            merged.push_back(window);
    }
    return merged;
}

}  // namespace wltcl::core
