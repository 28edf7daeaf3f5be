#include "wltcl/core/world_frame/site_file.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <ctime>
#include <fstream>
#include <sstream>

#include "wltcl/core/common/input_error.h"
#include "wltcl/core/io/atomic_file.h"
#include "wltcl/core/io/json_document.h"

namespace wltcl::core {
namespace {

using Json = nlohmann::json;
constexpr int kSiteVersion = 1;

Json vector3(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

class SiteReader {
public:
    SiteReader(const Json& document, std::string source) : document_(document), source_(std::move(source)) {}

    [[noreturn]] void fail(const std::string& field, const std::string& expected) const {
        throw InputError(source_ + ": field '" + field + "': expected " + expected);
    }
    const Json& field(const std::string& name) const {
        if (!document_.contains(name)) throw InputError(source_ + ": missing field '" + name + "'");
        return document_.at(name);
    }
    double number(const Json& value, const std::string& name) const {
        if (!value.is_number()) fail(name, "a number");
        return value.get<double>();
    }
    Eigen::Vector3d vector(const Json& value, const std::string& name) const {
        if (!value.is_array() || value.size() != 3) fail(name, "[x, y, z]");
        return {number(value[0], name), number(value[1], name), number(value[2], name)};
    }
    const Json& listOfFour(const std::string& name) const {
        const Json& value = field(name);
        if (!value.is_array() || value.size() != 4) fail(name, "a list of 4 entries, P1..P4");
        return value;
    }

private:
    const Json& document_;
    std::string source_;
};

Eigen::Isometry3d readTransform(const SiteReader& reader, const Json& value) {
    const std::string name = "T_world_from_platform";
    if (!value.is_array() || value.size() != 4) reader.fail(name, "a 4 x 4 matrix (4 rows)");
    Eigen::Matrix4d m;
    for (int r = 0; r < 4; ++r) {
        if (!value[static_cast<std::size_t>(r)].is_array() || value[static_cast<std::size_t>(r)].size() != 4)
            reader.fail(name, "a 4 x 4 matrix (rows of 4)");
        for (int c = 0; c < 4; ++c)
            m(r, c) = reader.number(value[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)], name);
    }
    const Eigen::Matrix3d rotation = m.topLeftCorner<3, 3>();
    if ((rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).norm() > 1e-6 || rotation.determinant() < 0.0 ||
        (m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-9)
        reader.fail(name, "a rigid transform (orthonormal rotation, last row 0 0 0 1)");
    Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
    transform.matrix() = m;
    return transform;
}

}  // namespace

std::string utcNow() {
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm utc{};
    gmtime_r(&now, &utc);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
    return text;
}

std::string siteToJson(const Site& site) {
    Json document;
    document["format"] = "wltcl-site";
    document["version"] = kSiteVersion;
    document["created"] = site.created;
    document["calibration_id"] = site.calibrationId;
    for (std::size_t i = 0; i < 4; ++i) {
        document["reflector_centres"].push_back(vector3(site.reflectorCentres[i]));
        document["reflector_boxes"].push_back(site.reflectorBoxes[i]);
        document["reflector_points"].push_back(site.reflectorPoints[i]);
        document["reflector_uncertainty_m"].push_back(site.reflectorUncertainty[i]);
    }
    for (int r = 0; r < 4; ++r) {
        Json row = Json::array();
        for (int c = 0; c < 4; ++c) row.push_back(site.worldFromPlatform.matrix()(r, c));
        document["T_world_from_platform"].push_back(row);
    }
    document["parking_area"] = {{"length", site.parkingArea.length},
                                {"width", site.parkingArea.width},
                                {"z_min", site.parkingArea.lowest},
                                {"z_max", site.parkingArea.highest}};
    document["warnings"] = site.warnings;
    return document.dump(2);
}

static Site parseSiteDocument(const Json& document, const std::string& source);

Site parseSite(const std::string& jsonText, const std::string& source) {
    return guardJsonRead(source, [&] { return parseSiteDocument(parseJsonText(jsonText, source), source); });
}

static Site parseSiteDocument(const Json& document, const std::string& source) {
    if (!document.is_object() || optionalText(document, "format", "", source) != "wltcl-site")
        throw InputError(source + ": not a WLTCL site file (field 'format' must be \"wltcl-site\")");
    const SiteReader reader(document, source);
    if (reader.number(reader.field("version"), "version") != kSiteVersion)
        reader.fail("version", std::to_string(kSiteVersion));
    Site site;
    site.created = optionalText(document, "created", "", source);
    site.calibrationId = optionalText(document, "calibration_id", "uncalibrated", source);
    const Json& centres = reader.listOfFour("reflector_centres");
    for (std::size_t i = 0; i < 4; ++i)
        site.reflectorCentres[i] = reader.vector(centres[i], "reflector_centres");
    if (document.contains("reflector_boxes")) {
        const Json& boxes = reader.listOfFour("reflector_boxes");
        for (std::size_t i = 0; i < 4; ++i) {
            if (!boxes[i].is_array() || boxes[i].size() != 6) reader.fail("reflector_boxes", "[x0, y0, z0, x1, y1, z1]");
            for (std::size_t j = 0; j < 6; ++j) site.reflectorBoxes[i][j] = reader.number(boxes[i][j], "reflector_boxes");
        }
    }
    site.worldFromPlatform = readTransform(reader, reader.field("T_world_from_platform"));
    const Json& area = reader.field("parking_area");
    if (!area.is_object()) reader.fail("parking_area", "an object");
    auto areaNumber = [&](const char* key) {
        if (!area.contains(key)) throw InputError(source + ": missing field 'parking_area." + key + "'");
        return reader.number(area.at(key), std::string("parking_area.") + key);
    };
    site.parkingArea = {areaNumber("length"), areaNumber("width"), areaNumber("z_min"), areaNumber("z_max")};
    if (site.parkingArea.length <= 0.0 || site.parkingArea.width <= 0.0)
        reader.fail("parking_area", "a positive length and width");
    if (site.parkingArea.highest <= site.parkingArea.lowest) reader.fail("parking_area.z_max", "more than z_min");
    return site;
}

Site loadSite(const std::filesystem::path& path) {
    std::ifstream in(path);
    if (!in) throw InputError(path.string() + ": cannot open the site file");
    std::stringstream text;
    text << in.rdbuf();
    return parseSite(text.str(), path.string());
}

void saveSite(const Site& site, const std::filesystem::path& path) {
    writeTextAtomically(path, siteToJson(site) + "\n", /*keepPrevious=*/true);
}

}  // namespace wltcl::core
