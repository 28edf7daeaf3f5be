#pragma once

#include <filesystem>

namespace wltcl::core {

// pcl::PCDReader trusts the header and crashes on some malformed files, so every PCD file is
// checked first: known keywords, consistent FIELDS/SIZE/TYPE/COUNT, POINTS = WIDTH x HEIGHT, and
// enough bytes for binary data. Throws InputError naming the file, the line and the field.
void checkPcdHeader(const std::filesystem::path& path);

}  // namespace wltcl::core
