#include "wltcl/core/world_frame/board_boxes_file.h"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "wltcl/core/common/input_error.h"
#include "wltcl/core/io/json_document.h"

namespace wltcl::core {
namespace {

std::vector<SelectionRegion> boxesFrom(const nlohmann::json& document, const std::string& source) {
    const char* key = document.is_object() && document.contains("reflector_boxes") ? "reflector_boxes" : "boxes";
    if (!document.is_object() || !document.contains(key) || !document[key].is_array())
        throw InputError(source + ": field 'boxes' must be a list of [x0, y0, z0, x1, y1, z1]");
    std::vector<SelectionRegion> regions;
    for (std::size_t i = 0; i < document[key].size(); ++i) {
        const auto& box = document[key][i];
        const std::string name = source + ": " + key + "[" + std::to_string(i) + "]";
        if (!box.is_array() || box.size() != 6 ||
            !std::all_of(box.begin(), box.end(), [](const auto& v) { return v.is_number(); }))
            throw InputError(name + " must be [x0, y0, z0, x1, y1, z1]");
        const Eigen::Vector3d low(box[0].get<double>(), box[1].get<double>(), box[2].get<double>());
        const Eigen::Vector3d high(box[3].get<double>(), box[4].get<double>(), box[5].get<double>());
        if (!low.allFinite() || !high.allFinite()) throw InputError(name + " must be six finite numbers");
        // A site made in the GUI keeps no boxes: they were drawn in the view's frame, not the platform's.
        if (low.isZero() && high.isZero())
            throw InputError(name + " is empty (a site made in the GUI keeps no boxes); give a boxes file");
        regions.push_back(SelectionRegion::box(low, high));
    }
    return regions;
}

}  // namespace

std::vector<SelectionRegion> parseBoardBoxes(const std::string& text, const std::string& source) {
    const nlohmann::json document = parseJsonText(text, source);
    return guardJsonRead(source, [&] { return boxesFrom(document, source); });
}

std::vector<SelectionRegion> readBoardBoxes(const std::filesystem::path& path) {
    const nlohmann::json document = readJsonFile(path, "board boxes file");
    return guardJsonRead(path.string(), [&] { return boxesFrom(document, path.string()); });
}

}  // namespace wltcl::core
