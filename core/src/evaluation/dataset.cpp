#include "wltcl/core/evaluation/dataset.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>

#include "wltcl/core/common/input_error.h"
#include "wltcl/core/io/atomic_file.h"
#include "wltcl/core/io/json_document.h"
#include "wltcl/core/io/cloud_io.h"
#include "wltcl/core/keypoints/compartment_locator.h"

namespace wltcl::core {
namespace {

using Json = nlohmann::json;

Json toJson(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

std::string sceneId(std::size_t index) {
    char name[32];
    std::snprintf(name, sizeof name, "truck_%04zu", index);
    return name;
}

Json truthDocument(const std::string& id, const TruckScene& scene, ScanVariant variant,
                   std::uint64_t seed, std::size_t points, const ScannerSettings& scanner) {
    Json keyPoints = Json::array();
    for (const auto& p : scene.truth.keyPoints) keyPoints.push_back(toJson(p));
    const auto& s = scene.spec;
    if (!hasCompartment(variant))
        return Json{{"id", id}, {"cloud", id + ".pcd"}, {"size_class", toString(scene.size)},
                    {"variant", toString(variant)}, {"seed", seed}, {"points", points}, {"frame", "world"},
                    {"expected", "no_compartment"}};
    return Json{{"id", id},
                {"cloud", id + ".pcd"},
                {"size_class", toString(scene.size)},
                {"body_type", toString(s.body)},
                {"variant", toString(variant)},
                {"seed", seed},
                {"points", points},
                {"frame", "world"},
                {"keypoints", keyPoints},
                {"keypoint_labels", {"front-left-bottom", "front-right-bottom", "rear-right-bottom",
                                     "rear-left-bottom", "front-left-top", "front-right-top",
                                     "rear-right-top", "rear-left-top"}},
                {"length", scene.truth.length},
                {"width", scene.truth.width},
                {"height", scene.truth.height},
                {"forward", toJson(scene.truth.forward)},
                {"scanner", {{"position", toJson(scanner.position)}, {"line_step_deg", scanner.phiStepDegrees}}},
                {"reflector_centres", {toJson(scene.reflectorCentres[0]), toJson(scene.reflectorCentres[1]),
                                       toJson(scene.reflectorCentres[2]), toJson(scene.reflectorCentres[3])}},
                {"truck", {{"floor_height", s.floorHeight}, {"wall_thickness", s.wallThickness},
                           {"slatted", s.slatted}, {"rear_gate", s.rearGate},
                           {"headboard_extra", s.headboardExtra}, {"cargo_items", s.cargoItems},
                           {"cab_length", s.cabLength}, {"cab_height", s.cabHeight},
                           {"cab_width", s.cabWidth}, {"cab_gap", s.cabGap},
                           {"right_fence_drop", s.rightFenceDrop}, {"cargo_against_rear", s.cargoAgainstRear}}}};
}

Eigen::Vector3d readVector(const Json& value, const std::string& where) {
    if (!value.is_array() || value.size() != 3 || !value[0].is_number() || !value[1].is_number() ||
        !value[2].is_number())
        throw InputError(where + ": expected [x, y, z]");
    return {value[0].get<double>(), value[1].get<double>(), value[2].get<double>()};
}

double readNumber(const Json& document, const std::string& key, const std::string& file) {
    if (!document.contains(key) || !document[key].is_number())
        throw InputError(file + ": field '" + key + "' must be a number");
    return document[key].get<double>();
}

// The platform turns about the vertical axis through the scanner, so neighbouring scan lines lie
// the horizontal distance times the platform step apart.
double farLineSpacing(const KeyPointSet& keyPoints, const Eigen::Vector3d& scanner, double stepDegrees) {
    double farthest = 0.0;
    for (const auto& p : keyPoints) farthest = std::max(farthest, (p - scanner).head<2>().norm());
    return farthest * stepDegrees * M_PI / 180.0;
}

DatasetEntry readEntry(const std::filesystem::path& path) {
    const std::string file = path.string();
    const Json document = readJsonFile(path, "truth file");
    if (!document.is_object()) throw InputError(file + ": expected a JSON object");
    DatasetEntry entry;
    entry.id = path.stem().string();
    const std::string cloud = optionalText(document, "cloud", entry.id + ".pcd", file);
    entry.cloud = path.parent_path() / cloud;
    entry.sizeClass = optionalText(document, "size_class", "", file);
    if (entry.sizeClass != "small" && entry.sizeClass != "medium" && entry.sizeClass != "large")
        throw InputError(file + ": field 'size_class' must be small, medium or large");
    entry.bodyType = optionalText(document, "body_type", "fence", file);
    if (document.contains("scanner")) {
        const Json& scanner = document["scanner"];
        if (!scanner.is_object()) throw InputError(file + ": field 'scanner' must be an object");
        entry.scanner = readVector(scanner.value("position", Json()), file + ": field 'scanner.position'");
    }
    if (document.contains("expected")) {
        if (document["expected"] != "no_compartment")
            throw InputError(file + ": field 'expected' must be \"no_compartment\" when present");
        entry.expectsCompartment = false;
        entry.sizeClass = "none";  // reported as their own group
        return entry;
    }
    if (!document.contains("keypoints") || !document["keypoints"].is_array() ||
        document["keypoints"].size() != 8)
        throw InputError(file + ": field 'keypoints' must hold 8 points");
    for (std::size_t i = 0; i < 8; ++i)
        entry.keyPoints[i] = readVector(document["keypoints"][i], file + ": keypoints[" + std::to_string(i) + "]");
    entry.forward = readVector(document.value("forward", Json()), file + ": field 'forward'");
    entry.length = readNumber(document, "length", file);
    entry.width = readNumber(document, "width", file);
    entry.height = readNumber(document, "height", file);
    if (entry.scanner)
        entry.farLineSpacing = farLineSpacing(entry.keyPoints, *entry.scanner,
                                              readNumber(document["scanner"], "line_step_deg", file + " (scanner)"));
    return entry;
}

bool isIndependentFolder(const std::filesystem::path& folder) {
    for (const auto& item : std::filesystem::directory_iterator(folder)) {
        const std::string name = item.path().filename().string();
        if (name.rfind("scene_", 0) == 0 && item.path().extension() == ".json") return true;
    }
    return false;
}

// scene_XXX.json of the independent generator: corners in K1..K8 order, front = cab end.
std::optional<DatasetEntry> readIndependentScene(const std::filesystem::path& path, SceneCloud which) {
    const std::string file = path.string();
    const Json document = readJsonFile(path, "truth file");
    if (!document.is_object()) throw InputError(file + ": expected a JSON object");
    const std::string number = path.stem().string().substr(6);
    DatasetEntry entry;
    entry.id = (which == SceneCloud::NoEnds ? "vehicle_nofr_" : "vehicle_") + number;
    entry.cloud = path.parent_path() / (entry.id + ".pcd");
    if (!std::filesystem::exists(entry.cloud)) {
        if (which == SceneCloud::NoEnds) return std::nullopt;
        throw InputError(file + ": its cloud " + entry.cloud.string() + " is missing");
    }
    if (!document.contains("class") || !document["class"].is_string())
        throw InputError(file + ": field 'class' must be small, medium, large or van");
    entry.sizeClass = document["class"].get<std::string>();
    if (entry.sizeClass != "small" && entry.sizeClass != "medium" && entry.sizeClass != "large" &&
        entry.sizeClass != "van")
        throw InputError(file + ": field 'class' must be small, medium, large or van");
    entry.bodyType = entry.sizeClass == "van" ? "box" : "fence";
    if (!document.contains("corners_world") || !document["corners_world"].is_array() ||
        document["corners_world"].size() != 8)
        throw InputError(file + ": field 'corners_world' must hold 8 points");
    for (std::size_t i = 0; i < 8; ++i)
        entry.keyPoints[i] = readVector(document["corners_world"][i],
                                        file + ": corners_world[" + std::to_string(i) + "]");
    const auto& k = entry.keyPoints;
    entry.forward = (k[0] + k[1] + k[4] + k[5] - k[2] - k[3] - k[6] - k[7]) / 4.0;
    if (entry.forward.head<2>().norm() < 1e-6)
        throw InputError(file + ": field 'corners_world': the front and rear corners coincide");
    entry.length = readNumber(document, "l", file);
    entry.width = readNumber(document, "w", file);
    entry.height = readNumber(document, "h", file);
    if (document.contains("lidar") && document["lidar"].is_object()) {
        const Json& lidar = document["lidar"];
        const Json phi = lidar.value("phi_deg", Json());
        entry.scanner = Eigen::Vector3d(readNumber(lidar, "x", file + " (lidar)"), readNumber(lidar, "y", file + " (lidar)"),
                                        readNumber(lidar, "z", file + " (lidar)"));
        if (phi.is_array() && phi.size() == 3 && phi[2].is_number())
            entry.farLineSpacing = farLineSpacing(entry.keyPoints, *entry.scanner, phi[2].get<double>());
    }
    return entry;
}

// The truth of a sweep's site, in the sweep's platform frame: where the boards lie, the frame's
// place in the world, the parking area.
Json yardDocument(const YardSettings& yard, const std::array<Eigen::Vector3d, 4>& reflectorCentres,
                  const Eigen::Isometry3d& platformFromWorld) {
    Json centres = Json::array();
    for (const auto& c : reflectorCentres) centres.push_back(toJson(platformFromWorld * c));
    Json transform = Json::array();
    const Eigen::Matrix4d worldFromPlatform = platformFromWorld.inverse().matrix();
    for (int r = 0; r < 4; ++r)
        transform.push_back({worldFromPlatform(r, 0), worldFromPlatform(r, 1), worldFromPlatform(r, 2), worldFromPlatform(r, 3)});
    return Json{{"reflector_centres_platform", centres},
                {"T_world_from_platform", transform},
                {"reflector_radius", yard.reflectorRadius},
                {"parking_area", {{"length", yard.parkingLength}, {"width", yard.parkingWidth}}}};
}

void writeYard(const std::filesystem::path& folder, const DatasetSettings& settings,
               const Eigen::Isometry3d& platformFromWorld) {
    std::mt19937_64 random(settings.seed * 1'000'003ull + 999'999ull);
    const TruckScene yard = makeEmptyYard(settings.yard, random);
    ScannerSettings fine = settings.scanner;  // the site set-up's high-resolution sweep
    fine.thetaStepDegrees = 0.1;
    fine.phiStepDegrees = 0.1;
    saveCloud(scanScene(yard, fine, platformFromWorld, settings.seed), folder / "yard_empty.pcd");
    writeTextAtomically(folder / "yard.json",
                        yardDocument(settings.yard, yard.reflectorCentres, platformFromWorld).dump(2) + "\n");
}

}  // namespace

SizeClass sizeClassForIndex(std::size_t index, const DatasetSettings& settings) {
    // Contiguous blocks in the shares: large first, then medium, then small.
    const double position = (static_cast<double>(index) + 0.5) / static_cast<double>(std::max<std::size_t>(1, settings.count));
    if (position < settings.largeShare) return SizeClass::Large;
    if (position < settings.largeShare + settings.mediumShare) return SizeClass::Medium;
    return SizeClass::Small;
}

void writeDataset(const std::filesystem::path& folder, const DatasetSettings& settings,
                  Progress& progress) {
    std::filesystem::create_directories(folder);
    if (settings.writeScenes) std::filesystem::create_directories(folder / "scenes");
    const Eigen::Isometry3d platformFromWorld = platformFromWorldOf(settings.scanner, settings.platformHeadingDegrees);
    // The classic scenes share one bay and one scanner place: one empty yard and one yard file.
    // A wide truck stands in a bay of its own, scanned from a place and heading of its own: its
    // scene is written in its own platform frame, with its own yard file.
    const bool wide = settings.yard.population == TruckPopulation::Wide;
    if (settings.writeScenes && !wide) writeYard(folder / "scenes", settings, platformFromWorld);
    const BodyType body = settings.variant == ScanVariant::Box ? BodyType::Box : BodyType::Fence;
    for (std::size_t i = 0; i < settings.count; ++i) {
        if (!settings.onlyScenes.empty() &&
            std::find(settings.onlyScenes.begin(), settings.onlyScenes.end(), i) == settings.onlyScenes.end())
            continue;
        throwIfCancelled(progress);
        progress.report(static_cast<double>(i) / static_cast<double>(settings.count), "scanning trucks");
        const std::uint64_t sceneSeed = settings.seed * 1'000'003ull + i;
        std::mt19937_64 random(sceneSeed);
        // The wider population draws its bay and scanner place per scene, from its own stream so
        // that the classic population's scenes stay as they were.
        std::mt19937_64 placeRandom(sceneSeed ^ 0x9E3779B97F4A7C15ull);
        const YardSettings yard = sceneYard(settings.yard, placeRandom);
        const ScannerSettings scanner = sceneScanner(yard, settings.scanner, placeRandom);
        const TruckScene scene =
            settings.variant == ScanVariant::EmptyBay
                ? makeBayWithoutTruck(yard, random)
                : makeTruckScene(sizeClassForIndex(i, settings), body, yard, random,
                                 settings.variant == ScanVariant::Flatbed);
        const Cloud cloud = scanVehicle(scene, settings.variant, yard, scanner, sceneSeed);
        const std::string id = sceneId(i);
        saveCloud(cloud, folder / (id + ".pcd"));
        if (settings.writeScenes) {
            const Eigen::Isometry3d scenePlatform = wide ? platformFromWorldOf(scanner, scanner.headingDegrees) : platformFromWorld;
            saveCloud(scanScene(scene, scanner, scenePlatform, sceneSeed), folder / "scenes" / (id + "_scene.pcd"));
            if (wide)
                writeTextAtomically(folder / "scenes" / (id + "_yard.json"),
                                    yardDocument(yard, scene.reflectorCentres, scenePlatform).dump(2) + "\n");
        }
        writeTextAtomically(folder / (id + ".json"),
                            truthDocument(id, scene, settings.variant, sceneSeed, cloud.size(), scanner).dump(2) + "\n");
    }
    progress.report(1.0, "dataset written");
}

std::vector<DatasetEntry> readDataset(const std::filesystem::path& folder, SceneCloud which) {
    std::error_code error;
    if (!std::filesystem::is_directory(folder, error))
        throw InputError(folder.string() + ": no such folder");
    const bool independent = isIndependentFolder(folder);
    std::vector<std::filesystem::path> files;
    for (const auto& item : std::filesystem::directory_iterator(folder)) {
        if (item.path().extension() != ".json") continue;
        const bool isScene = item.path().filename().string().rfind("scene_", 0) == 0;
        if (independent == isScene) files.push_back(item.path());
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) throw InputError(folder.string() + ": no truth files (*.json) in the folder");
    std::vector<DatasetEntry> entries;
    for (const auto& file : files) {
        guardJsonRead(file.string(), [&] {
            if (!independent) {
                entries.push_back(readEntry(file));
            } else if (auto entry = readIndependentScene(file, which)) {
                entries.push_back(std::move(*entry));
            }
        });
    }
    if (entries.empty()) throw InputError(folder.string() + ": no scene of the folder has that cloud");
    return entries;
}

std::vector<TruckEvaluation> evaluateDataset(const std::vector<DatasetEntry>& entries,
                                             const LocatorParameters& parameters, Progress& progress) {
    const CompartmentLocator locator(parameters);
    std::vector<TruckEvaluation> evaluations;
    for (std::size_t i = 0; i < entries.size(); ++i) {
        throwIfCancelled(progress);
        progress.report(static_cast<double>(i) / entries.size(), "evaluating trucks");
        const DatasetEntry& entry = entries[i];
        const auto loaded = loadCloud(entry.cloud);
        TruckEvaluation evaluation;
        evaluation.id = entry.id;
        evaluation.sizeClass = entry.sizeClass;
        evaluation.points = loaded.cloud->size();
        evaluation.expectsCompartment = entry.expectsCompartment;
        evaluation.farLineSpacing = entry.farLineSpacing;
        const auto start = std::chrono::steady_clock::now();
        LocatorResult result;
        try {
            NullProgress quiet;
            result = locator.locate(*loaded.cloud, entry.scanner, quiet);
        } catch (const InputError& error) {
            result.reason = error.what();
        }
        evaluation.runtimeMs =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        evaluation.located = result.located();
        evaluation.uncertain = result.uncertain();
        evaluation.reason = result.reason;
        evaluation.confidence = result.confidence;
        if (entry.expectsCompartment && (evaluation.located || evaluation.uncertain)) {
            const AddScore score = scoreKeyPoints(result.keyPoints, entry.keyPoints, entry.forward,
                                                  entry.length, entry.width, entry.height);
            (evaluation.located ? evaluation.score : evaluation.uncertainScore) = score;
        }
        evaluations.push_back(evaluation);
    }
    progress.report(1.0, "evaluation done");
    return evaluations;
}

}  // namespace wltcl::core
