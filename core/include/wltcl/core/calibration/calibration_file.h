#pragma once

#include <filesystem>
#include <string>

#include "wltcl/core/measurement/measurement_model.h"

namespace wltcl::core {

// What a calibration file (calibrationToJson) gives back: its id and the LiDAR's mounting.
struct CalibrationFile {
    std::string id;
    LidarMounting mounting;
};

// Reads the id and the mounting back; InputError names the file and the field.
CalibrationFile loadCalibration(const std::filesystem::path& path);
// The same from the file's text; `source` names it in the errors.
CalibrationFile parseCalibration(const std::string& text, const std::string& source);

}  // namespace wltcl::core
