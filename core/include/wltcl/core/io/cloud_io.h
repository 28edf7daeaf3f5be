#pragma once

#include <cstddef>
#include <filesystem>

#include "wltcl/core/common/point_types.h"

namespace wltcl::core {

struct LoadedCloud {
    Cloud::Ptr cloud;
    bool hasIntensity = false;
};

// Largest cloud we accept from a file: a 180 deg sweep is about 0.65 M points, a 360 deg
// calibration sweep about 1.3 M; anything far above that is a wrong file, not a scan.
inline constexpr std::size_t kMaxCloudPoints = 20'000'000;

// Reads a PCD or PLY file (by extension) with pcl_io. Needs fields x, y, z; takes intensity when
// present. Throws InputError naming the file and the problem.
LoadedCloud loadCloud(const std::filesystem::path& path);

// Writes binary PCD with x y z intensity, atomically: a temporary file in the same folder is
// renamed over the target, so a reader never sees half a file. Throws InputError on failure.
void saveCloud(const Cloud& cloud, const std::filesystem::path& path);

}  // namespace wltcl::core
