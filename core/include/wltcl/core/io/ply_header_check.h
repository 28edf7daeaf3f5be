#pragma once

#include <filesystem>

namespace wltcl::core {

// pcl::PLYReader reserves memory for every element the header declares before it reads one, so
// a small file declaring 10^9 vertices took 11.5 GB. Every PLY file is checked first: the
// declared elements must fit in the bytes the file has (at least two characters a value in
// ascii, the properties' sizes in binary). Throws InputError naming the file.
void checkPlyHeader(const std::filesystem::path& path);

}  // namespace wltcl::core
