#include "wltcl/core/calibration/calibration_file.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "wltcl/core/common/input_error.h"
#include "wltcl/core/io/json_document.h"

namespace wltcl::core {
namespace {

CalibrationFile calibrationFrom(const nlohmann::json& document, const std::string& source) {
    using Json = nlohmann::json;
    if (!document.is_object() || optionalText(document, "format", "", source) != "wltcl-calibration")
        throw InputError(source + ": not a WLTCL calibration file (field 'format' must be \"wltcl-calibration\")");
    // Returns a vector, not an Eigen expression: the expression would refer to a destroyed temporary.
    auto vector = [&](const char* key, double scale) -> Eigen::Vector3d {
        const Json& v = document.contains(key) ? document[key] : Json();
        if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
            throw InputError(source + ": field '" + key + "' must be three numbers");
        const Eigen::Vector3d value(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
        if (!value.allFinite()) throw InputError(source + ": field '" + key + "' must be three finite numbers");
        return value * scale;
    };
    CalibrationFile calibration;
    calibration.id = optionalText(document, "id", "", source);
    calibration.mounting.rotation = vector("w_deg", M_PI / 180.0);
    calibration.mounting.translation = vector("t_mm", 1e-3);
    return calibration;
}

}  // namespace

CalibrationFile parseCalibration(const std::string& text, const std::string& source) {
    const nlohmann::json document = parseJsonText(text, source);
    return guardJsonRead(source, [&] { return calibrationFrom(document, source); });
}

CalibrationFile loadCalibration(const std::filesystem::path& path) {
    const std::string source = path.string();
    const nlohmann::json document = readJsonFile(path, "calibration file");
    return guardJsonRead(source, [&] { return calibrationFrom(document, source); });
}

}  // namespace wltcl::core
