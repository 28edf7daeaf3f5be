#include "wltcl/core/world_frame/vehicle_presence.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numeric>
#include <vector>

namespace wltcl::core {
namespace {

constexpr std::int64_t kCellBias = std::int64_t{1} << 20;  // cells per axis either side of 0

std::uint64_t cellKey(std::int64_t x, std::int64_t y, std::int64_t z) {
    const auto pack = [](std::int64_t v) { return static_cast<std::uint64_t>(std::clamp<std::int64_t>(v + kCellBias, 0, 2 * kCellBias - 1)); };
    return pack(x) << 42 | pack(y) << 21 | pack(z);
}

// Union-find over cells, with path halving.
struct Components {
    explicit Components(std::size_t count) : parent(count) { std::iota(parent.begin(), parent.end(), 0u); }
    std::uint32_t root(std::uint32_t cell) {
        while (parent[cell] != cell) cell = parent[cell] = parent[parent[cell]];
        return cell;
    }
    void join(std::uint32_t a, std::uint32_t b) { parent[root(a)] = root(b); }
    std::vector<std::uint32_t> parent;
};

struct Occupancy {
    std::vector<std::uint64_t> cells;       // occupied cell keys, sorted
    std::vector<std::uint32_t> cellOfPoint;  // per finite point
    std::vector<std::size_t> points;        // indices into the cloud of the finite points
};

Occupancy occupy(const Cloud& cloud, double cellSize) {
    Occupancy occupancy;
    std::vector<std::uint64_t> keys;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        const auto& p = cloud[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
        const auto cell = [&](float v) { return static_cast<std::int64_t>(std::floor(v / cellSize)); };
        keys.push_back(cellKey(cell(p.x), cell(p.y), cell(p.z)));
        occupancy.points.push_back(i);
    }
    occupancy.cells = keys;
    std::sort(occupancy.cells.begin(), occupancy.cells.end());
    occupancy.cells.erase(std::unique(occupancy.cells.begin(), occupancy.cells.end()), occupancy.cells.end());
    occupancy.cellOfPoint.reserve(keys.size());
    for (const std::uint64_t key : keys) {
        const auto found = std::lower_bound(occupancy.cells.begin(), occupancy.cells.end(), key);
        occupancy.cellOfPoint.push_back(static_cast<std::uint32_t>(found - occupancy.cells.begin()));
    }
    return occupancy;
}

// Joins every occupied cell with its occupied neighbours (26-connectivity; each pair once).
Components connect(const std::vector<std::uint64_t>& cells) {
    Components components(cells.size());
    const auto unpack = [](std::uint64_t key, int shift) { return static_cast<std::int64_t>((key >> shift) & ((1u << 21) - 1)) - kCellBias; };
    for (std::size_t c = 0; c < cells.size(); ++c) {
        const std::int64_t x = unpack(cells[c], 42), y = unpack(cells[c], 21), z = unpack(cells[c], 0);
        for (int dx = -1; dx <= 1; ++dx)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dz = -1; dz <= 1; ++dz) {
                    const std::uint64_t neighbour = cellKey(x + dx, y + dy, z + dz);
                    if (neighbour <= cells[c]) continue;  // each pair once, and not the cell itself
                    const auto found = std::lower_bound(cells.begin() + static_cast<std::ptrdiff_t>(c), cells.end(), neighbour);
                    if (found != cells.end() && *found == neighbour)
                        components.join(static_cast<std::uint32_t>(c), static_cast<std::uint32_t>(found - cells.begin()));
                }
    }
    return components;
}

// Footprint along and across the object's main horizontal direction, and its top.
ObjectExtent measure(const Cloud& cloud, const std::vector<std::size_t>& members) {
    ObjectExtent extent;
    extent.points = members.size();
    if (members.empty()) return extent;
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const std::size_t i : members) mean += Eigen::Vector2d(cloud[i].x, cloud[i].y);
    mean /= static_cast<double>(members.size());
    Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
    for (const std::size_t i : members) {
        const Eigen::Vector2d d = Eigen::Vector2d(cloud[i].x, cloud[i].y) - mean;
        covariance += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(covariance);
    const Eigen::Vector2d along = solver.eigenvectors().col(1), across = solver.eigenvectors().col(0);
    double lowAlong = 1e300, highAlong = -1e300, lowAcross = 1e300, highAcross = -1e300, top = -1e300;
    for (const std::size_t i : members) {
        const Eigen::Vector2d p(cloud[i].x, cloud[i].y);
        lowAlong = std::min(lowAlong, p.dot(along));
        highAlong = std::max(highAlong, p.dot(along));
        lowAcross = std::min(lowAcross, p.dot(across));
        highAcross = std::max(highAcross, p.dot(across));
        top = std::max(top, static_cast<double>(cloud[i].z));
    }
    extent.length = highAlong - lowAlong;
    extent.width = highAcross - lowAcross;
    extent.height = top;
    return extent;
}

std::string describe(const ObjectExtent& object, const VehiclePresenceSettings& settings) {
    char text[256];
    std::snprintf(text, sizeof text,
                  "the largest object in the parking area is %.1f m x %.1f m and %.1f m high (%zu points); "
                  "a vehicle is at least %.1f m long and %.1f m high",
                  object.length, object.width, object.height, object.points, settings.minimumLength,
                  settings.minimumHeight);
    return text;
}

}  // namespace

VehiclePresence checkVehiclePresence(const Cloud& vehicleCloud, const VehiclePresenceSettings& settings) {
    VehiclePresence presence;
    const Occupancy occupancy = occupy(vehicleCloud, settings.cellSize);
    if (occupancy.points.empty()) {
        presence.reason = "no points in the parking area";
        return presence;
    }
    Components components = connect(occupancy.cells);
    std::vector<std::size_t> pointsPerRoot(occupancy.cells.size(), 0);
    for (const std::uint32_t cell : occupancy.cellOfPoint) ++pointsPerRoot[components.root(cell)];
    const auto largestRoot = static_cast<std::uint32_t>(
        std::max_element(pointsPerRoot.begin(), pointsPerRoot.end()) - pointsPerRoot.begin());
    std::vector<std::size_t> members;
    for (std::size_t j = 0; j < occupancy.points.size(); ++j)
        if (components.root(occupancy.cellOfPoint[j]) == largestRoot) members.push_back(occupancy.points[j]);

    presence.largest = measure(vehicleCloud, members);
    presence.present = presence.largest.points >= settings.minimumPoints &&
                       presence.largest.length >= settings.minimumLength &&
                       presence.largest.height >= settings.minimumHeight;
    if (!presence.present) presence.reason = describe(presence.largest, settings);
    return presence;
}

}  // namespace wltcl::core
