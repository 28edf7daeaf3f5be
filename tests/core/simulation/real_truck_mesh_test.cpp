// A real third-party drop-side truck (OpenMATERIAL, CC-BY-SA 4.0) scanned by our scanner model:
// geometry we did not design. Skips when ../shared/realdata does not hold the model.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "wltcl/core/common/input_error.h"
#include "wltcl/core/evaluation/add_metric.h"
#include "wltcl/core/keypoints/compartment_locator.h"
#include "wltcl/core/simulation/gltf_mesh.h"
#include "wltcl/core/simulation/loading_bay.h"
#include "wltcl/core/simulation/rotating_scanner.h"
#include "wltcl/core/simulation/truck_scene.h"

namespace wltcl::core {
namespace {

const std::filesystem::path kModel =
    std::filesystem::path(WLTCL_SHARED_DATA_DIR) / "truck_mesh_openmaterial" / "truck_example.gltf";

TEST(RealTruckMeshTest, DropSideBedIsLocatedWithinFivePercent) {
    if (!std::filesystem::exists(kModel)) GTEST_SKIP() << "third-party truck model absent: " << kModel;
    // The tarpaulin and its bows would close the bed; the upstream README names the node.
    TriangleMesh truck = loadGltfMesh(kModel, {"Truck_Bed_Cover_Canvas"});
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translate(Eigen::Vector3d(4.0, 2.25, 0.0));
    for (auto& v : truck.vertices) v = (pose * v.cast<double>()).cast<float>();

    TriangleMesh scene;
    scene.addTriangle({-20, -20, 0}, {40, -20, 0}, {40, 30, 0}, Material::Asphalt, 0);
    scene.addTriangle({-20, -20, 0}, {40, 30, 0}, {-20, 30, 0}, Material::Asphalt, 0);
    scene.append(truck);
    const YardSettings yard;
    const RayCaster caster(scene);
    const Cloud cloud = scanSweep(caster, scene, ScannerSettings{}, 21, [&](const ScanHit& hit, std::uint64_t) {
        const auto& p = hit.point;
        return p.x() >= 0 && p.x() <= yard.parkingLength && p.y() >= 0 && p.y() <= yard.parkingWidth &&
               p.z() >= yard.cropLowest && p.z() <= yard.cropHighest;
    });
    const LocatorResult result = CompartmentLocator().locate(cloud);
    ASSERT_TRUE(result.located()) << result.reason;

    // Inner bed corners from the upstream README (+-1 cm): x 0.37..6.95 (cab at -x), floor
    // 0.82, boards 1.32, half width 1.176; K1..K8 with the front at the cab.
    const double xs[4] = {0.37, 0.37, 6.95, 6.95}, ys[4] = {-1.176, 1.176, 1.176, -1.176};
    KeyPointSet truth;
    for (int i = 0; i < 8; ++i)
        truth[static_cast<std::size_t>(i)] = pose * Eigen::Vector3d(xs[i % 4], ys[i % 4], i < 4 ? 0.82 : 1.32);
    const AddScore score = scoreKeyPoints(result.keyPoints, truth, -Eigen::Vector3d::UnitX(), 6.58, 2.352, 0.5);
    std::cout << "real truck mesh: ADD " << score.add << " m, " << score.relativeError << " % of d\n";
    EXPECT_TRUE(score.correctAt(0.05)) << "ADD " << score.add << " m, " << score.relativeError << " %";
}

// The simulated bay with the mesh truck parked (wltcl-sim --truck-mesh): the mesh and its truth
// are placed by the pose, the bay keeps its ground and boards, and the truth is scored.
TEST(MeshTruckTest, TheMeshAndItsTruthAreParkedWhereThePoseSays) {
    if (!std::filesystem::exists(kModel)) GTEST_SKIP() << "third-party truck model absent: " << kModel;
    const auto truthFile = std::filesystem::path(WLTCL_SOURCE_DIR) / "bench" / "data" / "openmaterial_truck_truth.json";
    const YardSettings yard;
    const MeshTruck truck = loadMeshTruck(kModel, {"Truck_Bed_Cover_Canvas"}, "5,2,90", truthFile, yard);
    ASSERT_TRUE(truck.truth.has_value());
    // K1 (0.37, -1.176, 0.82) in the mesh frame, turned by 90 deg and moved to (5, 2).
    EXPECT_NEAR(truck.truth->keyPoints[0].x(), 5.0 + 1.176, 1e-9);
    EXPECT_NEAR(truck.truth->keyPoints[0].y(), 2.0 + 0.37, 1e-9);
    EXPECT_NEAR(truck.truth->length, 6.58, 1e-9);
    EXPECT_NEAR(truck.truth->width, 2.352, 1e-9);
    EXPECT_NEAR(truck.truth->height, 0.5, 1e-9);
    EXPECT_NEAR(truck.truth->forward.y(), -1.0, 1e-9) << "the cab end, turned with the mesh";
    const LoadingBay bay = makeLoadingBay(3, truck);
    EXPECT_TRUE(bay.hasTruck);
    EXPECT_TRUE(bay.truthKnown);
    EXPECT_GT(bay.scene.mesh.triangles.size(), truck.mesh.triangles.size()) << "ground and boards stay";
    const LoadingBay unscored = makeLoadingBay(3, loadMeshTruck(kModel, {}, "", {}, yard));
    EXPECT_FALSE(unscored.truthKnown);
}

TEST(MeshTruckTest, ABadPoseOrTruthIsNamedBeforeTheMeshIsRead) {
    const YardSettings yard;
    try {
        loadMeshTruck("/nonexistent/truck.gltf", {}, "5,2", {}, yard);
        FAIL();
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("--truck-pose expects X,Y,YAW"), std::string::npos) << error.what();
    }
    const auto truth = std::filesystem::temp_directory_path() / "wltcl_flat_truth.json";
    std::ofstream(truth) << R"({"keypoints": [[0,0,0],[0,0,0],[0,0,0],[0,0,0],[0,0,1],[0,0,1],[0,0,1],[0,0,1]]})";
    try {
        loadMeshTruck("/nonexistent/truck.gltf", {}, "", truth, yard);
        FAIL();
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("does not describe a box"), std::string::npos) << error.what();
    }
    std::filesystem::remove(truth);
}

TEST(GltfMeshTest, MissingAndCorruptFilesAreNamed) {
    EXPECT_THROW(loadGltfMesh("/nonexistent/truck.gltf"), InputError);
    const auto path = std::filesystem::temp_directory_path() / "wltcl_corrupt.gltf";
    std::ofstream(path) << "{ \"asset\": { \"version\": \"2.0\" }, \"meshes\": [ { \"primitives\": 7 } ] }";
    try {
        loadGltfMesh(path);
        FAIL();
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("wltcl_corrupt.gltf"), std::string::npos);
    }
    std::filesystem::remove(path);
}

}  // namespace
}  // namespace wltcl::core
