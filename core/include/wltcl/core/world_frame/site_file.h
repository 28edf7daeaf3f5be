#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "wltcl/core/world_frame/parking_area.h"

namespace wltcl::core {

// A commissioned loading bay: where the boards are, the world frame they define and the crop.
// Written once per site by `wltcl-cli site` (or the GUI's site set-up), read by every locate.
struct Site {
    std::array<Eigen::Vector3d, 4> reflectorCentres;                // platform frame
    std::array<std::array<double, 6>, 4> reflectorBoxes{};          // x0 y0 z0 x1 y1 z1, platform
    std::array<std::size_t, 4> reflectorPoints{};
    std::array<double, 4> reflectorUncertainty{};                   // metres
    Eigen::Isometry3d worldFromPlatform = Eigen::Isometry3d::Identity();
    ParkingArea parkingArea;
    std::string calibrationId = "uncalibrated";
    std::string created;                                            // ISO 8601, UTC
    std::vector<std::string> warnings;
};

// JSON text of the site file (documented in docs/site-file.md).
std::string siteToJson(const Site& site);
// Parses and checks a site file: a rigid transform, a positive parking area, four centres.
// Throws InputError naming the file and the field.
Site parseSite(const std::string& jsonText, const std::string& source);
Site loadSite(const std::filesystem::path& path);
// Atomic write; the previous file is kept as <name>.previous.
void saveSite(const Site& site, const std::filesystem::path& path);

std::string utcNow();

}  // namespace wltcl::core
