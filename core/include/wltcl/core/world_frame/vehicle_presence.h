#pragma once

#include <cstddef>
#include <string>

#include "wltcl/core/common/point_types.h"

namespace wltcl::core {

// What counts as a vehicle in the parking area. A truck is one connected object several metres
// long and over a metre high; people, pallets and cones beside it, or in an empty bay, are
// small objects on their own.
struct VehiclePresenceSettings {
    double cellSize = 0.2;          // m; points in touching cells belong to one object
    double minimumLength = 2.0;     // m, the object's longer footprint side
    double minimumHeight = 1.0;     // m above the ground (world z)
    std::size_t minimumPoints = 500;
};

// The footprint (along and across its main direction) and top of one connected object.
struct ObjectExtent {
    std::size_t points = 0;
    double length = 0.0;
    double width = 0.0;
    double height = 0.0;
};

struct VehiclePresence {
    bool present = false;
    ObjectExtent largest;  // the object with the most points
    std::string reason;    // why not, in words, when not present
};

// Is there a vehicle in the cropped world-frame cloud (z up, ground at 0)? The cloud is split
// into connected objects on a grid of cellSize, and the largest is measured.
VehiclePresence checkVehiclePresence(const Cloud& vehicleCloud, const VehiclePresenceSettings& settings = {});

}  // namespace wltcl::core
