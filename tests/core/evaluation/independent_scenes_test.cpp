// Scenes from a generator we did not write (../shared/independent-scenes): the format is read
// as documented there, and the locator hands nothing wrong to the robot on them. Skips with a
// message when the folder is absent. These 16 scans are a development sample; acceptance is
// measured elsewhere (docs/benchmarks.md), so the thresholds here guard against regressions.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "wltcl/core/common/input_error.h"
#include "wltcl/core/evaluation/dataset.h"

namespace wltcl::core {
namespace {

const std::filesystem::path kScenes =
    std::filesystem::path(WLTCL_SHARED_DATA_DIR).parent_path() / "independent-scenes";

bool scenesPresent() { return std::filesystem::exists(kScenes / "scene_000.json"); }

TEST(IndependentScenesTest, TheSceneFormatIsReadWithTheCabEndAsFront) {
    if (!scenesPresent()) GTEST_SKIP() << "independent scenes absent: " << kScenes;
    const auto entries = readDataset(kScenes);
    ASSERT_EQ(entries.size(), 16u);
    std::size_t vans = 0;
    for (const auto& entry : entries) {
        EXPECT_TRUE(std::filesystem::exists(entry.cloud)) << entry.cloud;
        EXPECT_NEAR(entry.forward.head<2>().norm(), entry.length, 0.05) << entry.id;  // front minus rear
        vans += entry.sizeClass == "van";
        EXPECT_EQ(entry.bodyType, entry.sizeClass == "van" ? "box" : "fence");
    }
    EXPECT_EQ(vans, 4u);
    // Vans have no no-ends cloud.
    EXPECT_EQ(readDataset(kScenes, SceneCloud::NoEnds).size(), 12u);
}

TEST(IndependentScenesTest, NothingWrongIsHandedOnAndMostTrucksAreLocatedByLabel) {
    if (!scenesPresent()) GTEST_SKIP() << "independent scenes absent: " << kScenes;
    NullProgress progress;
    const auto summary = summarise(evaluateDataset(readDataset(kScenes), LocatorParameters{}, progress));
    const ClassSummary& all = summary.at("all");
    EXPECT_EQ(all.falseLocalisations, 0u);
    EXPECT_GE(all.labelled5, 0.8);
    EXPECT_GE(summary.at("van").labelled5, 0.74) << "vans whose roof the scanner does not see";
    const auto noEnds = summarise(evaluateDataset(readDataset(kScenes, SceneCloud::NoEnds), LocatorParameters{}, progress));
    EXPECT_EQ(noEnds.at("all").falseLocalisations, 0u);
}

TEST(IndependentScenesTest, ASceneFileWithoutCornersIsNamed) {
    const auto folder = std::filesystem::temp_directory_path() / "wltcl_independent_bad";
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    std::ofstream(folder / "scene_000.json") << R"({"class": "small", "l": 4, "w": 2, "h": 1})";
    std::ofstream(folder / "vehicle_000.pcd") << "not read";
    try {
        readDataset(folder);
        FAIL() << "a scene without corners was accepted";
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("scene_000.json: field 'corners_world'"), std::string::npos)
            << error.what();
    }
    std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace wltcl::core
