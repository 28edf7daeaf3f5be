#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "wltcl/core/common/progress.h"
#include "wltcl/core/evaluation/evaluation_report.h"
#include "wltcl/core/keypoints/locator_parameters.h"
#include "wltcl/core/simulation/truck_scene.h"

namespace wltcl::core {

// One scanned truck of a dataset folder: ours (<id>.pcd, the vehicle cloud, and <id>.json, the
// truth) or the independent scene format (scene_XXX.json next to vehicle_XXX.pcd and
// vehicle_nofr_XXX.pcd, ../shared/independent-scenes/README.md).
struct DatasetEntry {
    std::string id;
    std::filesystem::path cloud;
    std::string sizeClass;  // small, medium, large, or van (independent scenes)
    std::string bodyType;
    KeyPointSet keyPoints;
    Eigen::Vector3d forward = Eigen::Vector3d::UnitX();
    double length = 0.0, width = 0.0, height = 0.0;
    bool expectsCompartment = true;  // false: a flatbed or an empty bay, "no compartment" is right
    // Metres between neighbouring scan lines at the compartment's corner farthest from the
    // scanner (issue 14: the accuracy against line spacing); 0 when the truth does not say.
    double farLineSpacing = 0.0;
    // Where the scanner stood, in the world frame, when the truth says: what a site tells the
    // locator in the product.
    std::optional<Eigen::Vector3d> scanner;
};

struct DatasetSettings {
    std::size_t count = 106;
    std::uint64_t seed = 1;
    ScanVariant variant = ScanVariant::Standard;
    // Class shares as in the paper's split (37 large, 40 medium, 29 small of 106).
    double largeShare = 37.0 / 106.0;
    double mediumShare = 40.0 / 106.0;
    YardSettings yard;  // yard.population Wide: the wider bay and trucks of issue 11
    ScannerSettings scanner;
    // Also write the raw sweeps in the platform frame: yard_empty.pcd (a high-resolution sweep
    // of the empty bay, for the site set-up), truck_NNNN_scene.pcd, and yard.json (the boards'
    // true centres and the true transform).
    bool writeScenes = false;
    double platformHeadingDegrees = 20.0;
    // Only these scenes of the `count` (empty: all): one truck of a dataset regenerated as it
    // was, for a test or a closer look. A scene's size class depends on the count, so the
    // count stays that of the dataset.
    std::vector<std::size_t> onlyScenes;
};

// The size class of scene `index` of `count`: large, medium, small blocks in the shares.
SizeClass sizeClassForIndex(std::size_t index, const DatasetSettings& settings);

// Generates, scans and writes every scene (atomically, one PCD and one JSON per truck); scene i
// depends only on (seed, i), so a dataset can be extended or regenerated piecewise.
void writeDataset(const std::filesystem::path& folder, const DatasetSettings& settings,
                  Progress& progress);

// Which clouds of an independent-scene folder to read (our own folders hold one variant each).
enum class SceneCloud { Standard, NoEnds };

// Reads every truth file of the folder, sorted by id: <id>.json of ours, or scene_XXX.json of
// the independent format with the cloud chosen by `which` (a scene without a no-ends cloud, a
// van, is left out of NoEnds). Throws InputError naming the file and field.
std::vector<DatasetEntry> readDataset(const std::filesystem::path& folder,
                                      SceneCloud which = SceneCloud::Standard);

// Locates every truck and scores it against its truth.
std::vector<TruckEvaluation> evaluateDataset(const std::vector<DatasetEntry>& entries,
                                             const LocatorParameters& parameters, Progress& progress);

}  // namespace wltcl::core
