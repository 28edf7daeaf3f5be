#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "wltcl/core/world_frame/selection_region.h"

namespace wltcl::core {

// The boxes an engineer drew around the reflective boards, in the platform frame: a JSON file
// with "boxes" (or a scene file's "reflector_boxes"), each [x0, y0, z0, x1, y1, z1] in metres.
// InputError names the file and the box when one is not six numbers or is empty.
std::vector<SelectionRegion> readBoardBoxes(const std::filesystem::path& path);
// The same from the file's text; `source` names it in the errors.
std::vector<SelectionRegion> parseBoardBoxes(const std::string& text, const std::string& source);

}  // namespace wltcl::core
