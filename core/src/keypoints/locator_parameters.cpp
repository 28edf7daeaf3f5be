#include "wltcl/core/keypoints/locator_parameters.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include "wltcl/core/common/input_error.h"
#include "wltcl/core/io/json_document.h"

namespace wltcl::core {
namespace {

using Json = nlohmann::json;

struct Field {
    std::function<void(const Json&, LocatorParameters&, const std::string& where)> read;
    std::function<Json(const LocatorParameters&)> write;
};

[[noreturn]] void badValue(const std::string& where, const std::string& expected) {
    throw InputError(where + ": expected " + expected);
}

double rangeChecked(const Json& value, const std::string& where, double low, double high) {
    if (!value.is_number()) badValue(where, "a number");
    const double v = value.get<double>();
    if (!(v >= low && v <= high))
        badValue(where, "a value in [" + Json(low).dump() + ", " + Json(high).dump() + "], got " + value.dump());
    return v;
}

Field number(double LocatorParameters::*member, double low, double high) {
    return {[=](const Json& value, LocatorParameters& p, const std::string& where) {
                p.*member = rangeChecked(value, where, low, high);
            },
            [=](const LocatorParameters& p) { return Json(p.*member); }};
}

template <typename Group>
Field nestedNumber(Group LocatorParameters::*group, double Group::*member, double low, double high) {
    return {[=](const Json& value, LocatorParameters& p, const std::string& where) {
                (p.*group).*member = rangeChecked(value, where, low, high);
            },
            [=](const LocatorParameters& p) { return Json((p.*group).*member); }};
}

Field flag(bool LocatorParameters::*member) {
    return {[=](const Json& value, LocatorParameters& p, const std::string& where) {
                if (!value.is_boolean()) badValue(where, "true or false");
                p.*member = value.get<bool>();
            },
            [=](const LocatorParameters& p) { return Json(p.*member); }};
}

const std::map<std::string, Field>& fields() {
    static const std::map<std::string, Field> all = {
        {"neighbours",
         {[](const Json& value, LocatorParameters& p, const std::string& where) {
              if (!value.is_number_integer()) badValue(where, "an integer");
              const int v = value.get<int>();
              if (v < 8 || v > 100) badValue(where, "an integer in [8, 100], got " + value.dump());
              p.neighbours = v;
          },
          [](const LocatorParameters& p) { return Json(p.neighbours); }}},
        {"minimum_points",
         {[](const Json& value, LocatorParameters& p, const std::string& where) {
              if (!value.is_number_integer() || value.get<long long>() < 50)
                  badValue(where, "an integer of at least 50");
              p.minimumPoints = value.get<std::size_t>();
          },
          [](const LocatorParameters& p) { return Json(p.minimumPoints); }}},
        {"region_angle_deg", number(&LocatorParameters::regionAngleDegrees, 1.0, 60.0)},
        {"voxel_size_m", number(&LocatorParameters::voxelSize, 0.0, 0.2)},
        {"fusion", flag(&LocatorParameters::fusion)},
        {"completion", flag(&LocatorParameters::completion)},
        {"snap_ends", flag(&LocatorParameters::snapEnds)},
        {"fusion_distance_ratio",
         nestedNumber(&LocatorParameters::fusionSettings, &LineFusionSettings::distanceRatio, 0.0, 1.0)},
        {"fusion_perpendicular_factor",
         nestedNumber(&LocatorParameters::fusionSettings, &LineFusionSettings::perpendicularFactor,
                      0.0, 100.0)},
        {"fusion_magnitude_m",
         nestedNumber(&LocatorParameters::fusionSettings, &LineFusionSettings::magnitude, 0.5, 100.0)},
        {"edge_angle_deg",
         nestedNumber(&LocatorParameters::edgeSettings, &EdgeSelectionSettings::angleDegrees, 0.5, 45.0)},
        {"edge_distance_m",
         nestedNumber(&LocatorParameters::edgeSettings, &EdgeSelectionSettings::maximumDistance, 0.5, 10.0)},
        {"duplicate_distance_m",
         nestedNumber(&LocatorParameters::edgeSettings, &EdgeSelectionSettings::duplicateDistance, 0.0, 2.0)},
        {"inward_margin_m",
         nestedNumber(&LocatorParameters::regionSettings, &LoadableRegionSettings::inwardMargin, 0.0, 1.0)},
        {"maximum_stack_height_m",
         nestedNumber(&LocatorParameters::regionSettings, &LoadableRegionSettings::maximumStackHeight,
                      0.0, 5.0)},
        {"edge_method",
         {[](const Json& value, LocatorParameters& p, const std::string& where) {
              const std::string text = value.is_string() ? value.get<std::string>() : "";
              if (text == "cross-section") p.edgeMethod = EdgeMethod::CrossSection;
              else if (text == "paper") p.edgeMethod = EdgeMethod::Paper;
              else badValue(where, "\"cross-section\" or \"paper\"");
          },
          [](const LocatorParameters& p) {
              return Json(p.edgeMethod == EdgeMethod::CrossSection ? "cross-section" : "paper");
          }}},
        {"edge_length_fraction",
         nestedNumber(&LocatorParameters::crossSectionSettings,
                      &CrossSectionSettings::minimumLengthFraction, 0.05, 1.0)},
        {"min_length_m", nestedNumber(&LocatorParameters::limits, &PlausibilityLimits::minimumLength, 0.5, 30.0)},
        {"max_length_m", nestedNumber(&LocatorParameters::limits, &PlausibilityLimits::maximumLength, 0.5, 30.0)},
        {"min_width_m", nestedNumber(&LocatorParameters::limits, &PlausibilityLimits::minimumWidth, 0.3, 5.0)},
        {"max_width_m", nestedNumber(&LocatorParameters::limits, &PlausibilityLimits::maximumWidth, 0.3, 5.0)},
        {"min_height_m", nestedNumber(&LocatorParameters::limits, &PlausibilityLimits::minimumHeight, 0.0, 5.0)},
        {"max_height_m", nestedNumber(&LocatorParameters::limits, &PlausibilityLimits::maximumHeight, 0.0, 5.0)},
        {"min_floor_height_m",
         nestedNumber(&LocatorParameters::limits, &PlausibilityLimits::minimumFloorHeight, -100.0, 5.0)},
        {"max_floor_height_m",
         nestedNumber(&LocatorParameters::limits, &PlausibilityLimits::maximumFloorHeight, -100.0, 10.0)},
        {"typical_floor_thickness_m",
         nestedNumber(&LocatorParameters::crossSectionSettings, &CrossSectionSettings::typicalFloorThickness,
                      0.0, 0.5)},
        {"confidence_threshold",
         nestedNumber(&LocatorParameters::confidence, &ConfidenceSettings::threshold, 0.0, 1.0)},
        {"confidence_cab_guess_cap",
         nestedNumber(&LocatorParameters::confidence, &ConfidenceSettings::frontGuessCap, 0.0, 1.0)},
        {"confidence_doubt_cap",
         nestedNumber(&LocatorParameters::confidence, &ConfidenceSettings::doubtCap, 0.0, 1.0)},
        {"cab_direction",
         {[](const Json& value, LocatorParameters& p, const std::string& where) {
              const std::string text = value.is_string() ? value.get<std::string>() : "";
              if (text == "auto") p.cabDirection = CabDirection::Automatic;
              else if (text == "+x") p.cabDirection = CabDirection::PlusX;
              else if (text == "-x") p.cabDirection = CabDirection::MinusX;
              else badValue(where, "\"auto\", \"+x\" or \"-x\"");
          },
          [](const LocatorParameters& p) {
              return Json(p.cabDirection == CabDirection::Automatic ? "auto"
                          : p.cabDirection == CabDirection::PlusX   ? "+x"
                                                                    : "-x");
          }}},
    };
    return all;
}

// A minimum above its maximum can never be met: every truck would be refused.
void checkConsistency(const LocatorParameters& p, const std::string& source) {
    auto ordered = [&](double low, double high, const char* lowKey, const char* highKey) {
        if (low > high)
            throw InputError(source + ": parameter '" + lowKey + "' (" + Json(low).dump() + ") is above '" +
                             highKey + "' (" + Json(high).dump() + ")");
    };
    ordered(p.limits.minimumLength, p.limits.maximumLength, "min_length_m", "max_length_m");
    ordered(p.limits.minimumWidth, p.limits.maximumWidth, "min_width_m", "max_width_m");
    ordered(p.limits.minimumHeight, p.limits.maximumHeight, "min_height_m", "max_height_m");
    ordered(p.limits.minimumFloorHeight, p.limits.maximumFloorHeight, "min_floor_height_m", "max_floor_height_m");
    // A cap above the threshold would let a guessed cab end or a failed check through.
    ordered(p.confidence.frontGuessCap, p.confidence.threshold, "confidence_cab_guess_cap", "confidence_threshold");
    ordered(p.confidence.doubtCap, p.confidence.threshold, "confidence_doubt_cap", "confidence_threshold");
}

}  // namespace

LocatorParameters parseLocatorParameters(const std::string& jsonText, const std::string& source) {
    const Json document = parseJsonText(jsonText, source);
    if (!document.is_object()) throw InputError(source + ": expected a JSON object of parameters");
    LocatorParameters parameters;
    for (const auto& [key, value] : document.items()) {
        const auto field = fields().find(key);
        if (field == fields().end())
            throw InputError(source + ": unknown parameter '" + key + "'");
        field->second.read(value, parameters, source + ": parameter '" + key + "'");
    }
    checkConsistency(parameters, source);
    return parameters;
}

LocatorParameters loadLocatorParameters(const std::filesystem::path& path) {
    std::ifstream in(path);
    if (!in) throw InputError(path.string() + ": cannot open the parameter file");
    std::stringstream text;
    text << in.rdbuf();
    return parseLocatorParameters(text.str(), path.string());
}

std::string locatorParametersToJson(const LocatorParameters& parameters) {
    Json document = Json::object();
    for (const auto& [key, field] : fields()) document[key] = field.write(parameters);
    return document.dump(2);
}

}  // namespace wltcl::core
