#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "wltcl/core/simulation/triangle_mesh.h"

namespace wltcl::core {

// Reads the triangles of a glTF 2.0 file (.gltf or .glb) with tinygltf, node transforms applied,
// converted from glTF's y-up to our z-up frame ((x, y, z) -> (x, -z, y)). Nodes whose name starts
// with one of skipPrefixes are left out with their children (e.g. a tarpaulin over a bed).
// Every triangle gets `material`. Throws InputError naming the file and the problem.
TriangleMesh loadGltfMesh(const std::filesystem::path& path,
                          const std::vector<std::string>& skipPrefixes = {},
                          Material material = Material::Metal);

}  // namespace wltcl::core
