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

// The windows of a convex region given by its corners, the scanner outside it seen from above:
// each corner's angle is taken as an offset from the angle of the region's middle, so a region
// seen over 150 deg is one stretch, and a stretch across 0/180 deg becomes two windows.
std::vector<PlatformWindow> windowsThrough(const std::vector<Eigen::Vector3d>& corners, const LidarMounting& mounting,
                                           double margin) {
    Eigen::Vector3d middle = Eigen::Vector3d::Zero();
    for (const auto& corner : corners) middle += corner;
    middle /= static_cast<double>(corners.size());
    const double centre = anglesThrough(middle, mounting).front();
    double low = 0.0, high = 0.0;
    for (const auto& corner : corners)
        for (const double angle : anglesThrough(corner, mounting)) {
            const double offset = std::remainder(angle - centre, 180.0);
            low = std::min(low, offset);
            high = std::max(high, offset);
        }
    low += centre - margin;
    high += centre + margin;
    if (high - low >= 180.0) return {{0.0, 180.0}};
    if (low < 0.0) return {{0.0, high}, {low + 180.0, 180.0}};
    if (high > 180.0) return {{0.0, high - 180.0}, {low, 180.0}};
    return {{low, high}};
}

}  // namespace

std::vector<PlatformWindow> boardDetailWindows(const std::vector<Eigen::AlignedBox3d>& boxes, const LidarMounting& mounting,
                                               double marginDegrees) {
    std::vector<PlatformWindow> windows;
    for (const auto& box : boxes) {
        if (box.isEmpty()) throw InputError("a board box is empty (its low corner is above its high corner)");
        if (box.contains(Eigen::Vector3d::Zero()))
            throw InputError("a board box holds the scanner itself; draw it around the board on the ground");
        std::vector<Eigen::Vector3d> corners;
        for (int corner = 0; corner < 8; ++corner) corners.push_back(box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner)));
        for (const auto& window : windowsThrough(corners, mounting, marginDegrees)) windows.push_back(window);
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

PlatformWindow parkingAreaWindow(const Site& site, const LidarMounting& mounting, double marginDegrees) {
    const Eigen::Isometry3d platformFromWorld = site.worldFromPlatform.inverse();
    const ParkingArea& area = site.parkingArea;
    std::vector<Eigen::Vector3d> corners;
    for (const double x : {0.0, area.length})
        for (const double y : {0.0, area.width})
            for (const double z : {area.lowest, area.highest}) corners.push_back(platformFromWorld * Eigen::Vector3d(x, y, z));
    // Seen from above the scanner stands outside the area (1-4 m beside it); inside, every plane crosses it.
    const Eigen::Vector3d scanner = site.worldFromPlatform * Eigen::Vector3d::Zero();
    if (scanner.x() >= 0.0 && scanner.x() <= area.length && scanner.y() >= 0.0 && scanner.y() <= area.width) return {0.0, 180.0};
    const auto windows = windowsThrough(corners, mounting, marginDegrees);
    if (windows.size() != 1) return {0.0, 180.0};  // across 0/180 deg: one sweep cannot do less
    return windows.front();
}

}  // namespace wltcl::core
