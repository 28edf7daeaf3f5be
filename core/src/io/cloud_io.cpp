#include "wltcl/core/io/cloud_io.h"

#include <pcl/PCLPointCloud2.h>
#include <pcl/console/print.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include <algorithm>
#include <cctype>
#include <string>

#include "wltcl/core/common/input_error.h"
#include "wltcl/core/io/atomic_file.h"
#include "wltcl/core/io/pcd_header_check.h"
#include "wltcl/core/io/ply_header_check.h"

namespace wltcl::core {
namespace {

std::string lowerExtension(const std::filesystem::path& path) {
    auto extension = path.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return extension;
}

bool hasField(const pcl::PCLPointCloud2& blob, const std::string& name) {
    return std::any_of(blob.fields.begin(), blob.fields.end(),
                       [&](const pcl::PCLPointField& field) { return field.name == name; });
}

// The readers print their own diagnostics to stderr; we turn failures into one InputError
// message instead, so silence them while reading.
class QuietPclConsole {
public:
    QuietPclConsole() : previous_(pcl::console::getVerbosityLevel()) {
        pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
    }
    ~QuietPclConsole() { pcl::console::setVerbosityLevel(previous_); }

private:
    pcl::console::VERBOSITY_LEVEL previous_;
};

pcl::PCLPointCloud2 readBlob(const std::filesystem::path& path) {
    const auto extension = lowerExtension(path);
    pcl::PCLPointCloud2 blob;
    int status = -1;
    QuietPclConsole quiet;
    try {
        if (extension == ".pcd") {
            checkPcdHeader(path);
            pcl::PCDReader reader;
            status = reader.read(path.string(), blob);
        } else if (extension == ".ply") {
            checkPlyHeader(path);
            pcl::PLYReader reader;
            status = reader.read(path.string(), blob);
        } else {
            throw InputError(path.string() + ": unknown cloud format '" + extension +
                             "' (expected .pcd or .ply)");
        }
    } catch (const InputError&) {
        throw;
    } catch (const std::exception& error) {
        throw InputError(path.string() + ": not a readable point cloud (" + error.what() + ")");
    }
    if (status < 0)
        throw InputError(path.string() + ": not a readable " + extension.substr(1) +
                         " point cloud (corrupt or truncated)");
    return blob;
}

void checkBlob(const std::filesystem::path& path, const pcl::PCLPointCloud2& blob) {
    for (const char* axis : {"x", "y", "z"})
        if (!hasField(blob, axis))
            throw InputError(path.string() + ": the cloud has no '" + axis +
                             "' field (expected x, y, z and optionally intensity)");
    const std::size_t points = static_cast<std::size_t>(blob.width) * blob.height;
    if (points > kMaxCloudPoints)
        throw InputError(path.string() + ": " + std::to_string(points) +
                         " points is more than the limit of " + std::to_string(kMaxCloudPoints));
    if (blob.data.size() < points * blob.point_step)
        throw InputError(path.string() + ": the point data is shorter than its header says");
}

}  // namespace

LoadedCloud loadCloud(const std::filesystem::path& path) {
    std::error_code error;
    if (!std::filesystem::is_regular_file(path, error))
        throw InputError(path.string() + ": no such file");
    if (std::filesystem::file_size(path, error) == 0)
        throw InputError(path.string() + ": the file is empty");

    const auto blob = readBlob(path);
    checkBlob(path, blob);

    LoadedCloud loaded;
    loaded.cloud.reset(new Cloud);
    loaded.hasIntensity = hasField(blob, "intensity");
    if (loaded.hasIntensity) {
        pcl::fromPCLPointCloud2(blob, *loaded.cloud);
    } else {
        pcl::PointCloud<pcl::PointXYZ> positions;
        pcl::fromPCLPointCloud2(blob, positions);
        loaded.cloud->resize(positions.size());
        for (std::size_t i = 0; i < positions.size(); ++i) {
            auto& point = (*loaded.cloud)[i];
            point.x = positions[i].x;
            point.y = positions[i].y;
            point.z = positions[i].z;
            point.intensity = 0.0f;
        }
    }
    loaded.cloud->width = static_cast<std::uint32_t>(loaded.cloud->size());
    loaded.cloud->height = 1;
    return loaded;
}

void saveCloud(const Cloud& cloud, const std::filesystem::path& path) {
    writeFileAtomically(path, [&](const std::filesystem::path& temporary) {
        pcl::PCDWriter writer;
        Cloud flat = cloud;
        flat.width = static_cast<std::uint32_t>(flat.size());
        flat.height = 1;
        if (flat.empty()) {
            // PCL refuses to write an empty cloud; an empty PCD is still a valid answer.
            throw InputError(path.string() + ": refusing to write an empty cloud");
        }
        if (writer.writeBinary(temporary.string(), flat) < 0)
            throw InputError(path.string() + ": cannot write the PCD file");
    });
}

}  // namespace wltcl::core
