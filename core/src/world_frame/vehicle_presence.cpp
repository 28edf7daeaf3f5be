#include "wltcl/core/world_frame/vehicle_presence.h"

#include "wltcl/core/common/point_array.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numeric>
#include <vector>

namespace wltcl::core {
namespace {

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

// A dense grid over the cloud's bounding box; coarser cells when the box is very large (an
// uncropped scene), so it stays within a few megabytes.
constexpr std::size_t kMostGridCells = std::size_t{2} << 20;

constexpr std::uint32_t kNoCell = 0xFFFFFFFFu;  // a point that is not finite

struct Occupancy {
    PointArray<std::uint32_t> cellOfPoint;  // per cloud point: its occupied cell, or kNoCell
    std::size_t finitePoints = 0;
    PointArray<std::int32_t> grid;           // per grid cell: its occupied cell, or -1
    std::vector<Eigen::Vector3i> occupied;   // grid coordinates of each occupied cell
    Eigen::Vector3i size = Eigen::Vector3i::Zero();

    std::int32_t at(const Eigen::Vector3i& c) const {
        if ((c.array() < 0).any() || (c.array() >= size.array()).any()) return -1;
        return grid[static_cast<std::size_t>(c.x()) + static_cast<std::size_t>(size.x()) *
                                                          (static_cast<std::size_t>(c.y()) + static_cast<std::size_t>(size.y()) * static_cast<std::size_t>(c.z()))];
    }
};

Occupancy occupy(const Cloud& cloud, double cellSize) {
    Occupancy occupancy;
    Eigen::Vector3d lowest = Eigen::Vector3d::Constant(1e300), highest = Eigen::Vector3d::Constant(-1e300);
    for (const auto& p : cloud) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
        ++occupancy.finitePoints;
        const Eigen::Vector3d v(p.x, p.y, p.z);
        lowest = lowest.cwiseMin(v);
        highest = highest.cwiseMax(v);
    }
    if (occupancy.finitePoints == 0) return occupancy;
    const auto cellsFor = [&](double cell) {
        return Eigen::Vector3i(((highest - lowest) / cell).array().floor().cast<int>() + 1);
    };
    while (cellsFor(cellSize).cast<double>().prod() > static_cast<double>(kMostGridCells)) cellSize *= 1.25;
    occupancy.size = cellsFor(cellSize);
    occupancy.grid.assign(static_cast<std::size_t>(occupancy.size.cast<std::int64_t>().prod()), -1);
    occupancy.cellOfPoint.resize(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        const auto& p = cloud[i];
        occupancy.cellOfPoint[i] = kNoCell;
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
        const Eigen::Vector3d v(p.x, p.y, p.z);
        const Eigen::Vector3i c = ((v - lowest) / cellSize).array().floor().cast<int>().min(occupancy.size.array() - 1);
        const std::size_t index = static_cast<std::size_t>(c.x()) +
                                  static_cast<std::size_t>(occupancy.size.x()) *
                                      (static_cast<std::size_t>(c.y()) + static_cast<std::size_t>(occupancy.size.y()) * static_cast<std::size_t>(c.z()));
        if (occupancy.grid[index] < 0) {
            occupancy.grid[index] = static_cast<std::int32_t>(occupancy.occupied.size());
            occupancy.occupied.push_back(c);
        }
        occupancy.cellOfPoint[i] = static_cast<std::uint32_t>(occupancy.grid[index]);
    }
    return occupancy;
}

// Joins every occupied cell with its occupied neighbours (26-connectivity).
Components connect(const Occupancy& occupancy) {
    Components components(occupancy.occupied.size());
    for (std::size_t cell = 0; cell < occupancy.occupied.size(); ++cell)
        for (int dx = -1; dx <= 1; ++dx)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dz = -1; dz <= 1; ++dz) {
                    const std::int32_t other = occupancy.at(occupancy.occupied[cell] + Eigen::Vector3i(dx, dy, dz));
                    if (other > static_cast<std::int32_t>(cell)) components.join(static_cast<std::uint32_t>(cell), static_cast<std::uint32_t>(other));
                }
    return components;
}

// Footprint along and across the object's main horizontal direction, and its top, of the
// points `belongs` accepts.
template <class Belongs>
ObjectExtent measure(const Cloud& cloud, Belongs belongs) {
    ObjectExtent extent;
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        if (!belongs(i)) continue;
        mean += Eigen::Vector2d(cloud[i].x, cloud[i].y);
        ++extent.points;
    }
    if (extent.points == 0) return extent;
    mean /= static_cast<double>(extent.points);
    Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        if (!belongs(i)) continue;
        const Eigen::Vector2d d = Eigen::Vector2d(cloud[i].x, cloud[i].y) - mean;
        covariance += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(covariance);
    const Eigen::Vector2d along = solver.eigenvectors().col(1), across = solver.eigenvectors().col(0);
    double lowAlong = 1e300, highAlong = -1e300, lowAcross = 1e300, highAcross = -1e300, top = -1e300;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        if (!belongs(i)) continue;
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
    if (occupancy.finitePoints == 0) {
        presence.reason = "no points in the parking area";
        return presence;
    }
    Components components = connect(occupancy);
    std::vector<std::uint32_t> rootOfCell(occupancy.occupied.size());
    std::vector<std::size_t> pointsPerRoot(occupancy.occupied.size(), 0);
    for (std::uint32_t cell = 0; cell < rootOfCell.size(); ++cell) rootOfCell[cell] = components.root(cell);
    for (const std::uint32_t cell : occupancy.cellOfPoint)
        if (cell != kNoCell) ++pointsPerRoot[rootOfCell[cell]];
    const auto largest = static_cast<std::uint32_t>(
        std::max_element(pointsPerRoot.begin(), pointsPerRoot.end()) - pointsPerRoot.begin());
    presence.largest = measure(vehicleCloud, [&](std::size_t i) {
        const std::uint32_t cell = occupancy.cellOfPoint[i];
        return cell != kNoCell && rootOfCell[cell] == largest;
    });
    presence.present = presence.largest.points >= settings.minimumPoints &&
                       presence.largest.length >= settings.minimumLength &&
                       presence.largest.height >= settings.minimumHeight;
    if (!presence.present) presence.reason = describe(presence.largest, settings);
    return presence;
}

}  // namespace wltcl::core
