#include "wltcl/core/simulation/loading_bay.h"

#include <cmath>
#include <random>
#include <sstream>

#include "wltcl/core/common/input_error.h"
#include "wltcl/core/io/json_document.h"
#include "wltcl/core/simulation/gltf_mesh.h"
#include "wltcl/core/world_frame/site_setup.h"

namespace wltcl::core {

LoadingBay makeLoadingBay(std::uint64_t seed, std::optional<SizeClass> truck) {
    LoadingBay bay;
    bay.platformFromWorld = platformFromWorldOf(bay.scanner, bay.headingDegrees);
    std::mt19937_64 random(seed);
    bay.hasTruck = truck.has_value();
    bay.scene = truck ? makeTruckScene(*truck, BodyType::Fence, bay.yard, random) : makeEmptyYard(bay.yard, random);
    return bay;
}

namespace {

// "X,Y,YAW": where the mesh frame's origin stands in the world and its heading about z.
Eigen::Isometry3d parkingPose(const std::string& text, const YardSettings& yard) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    if (text.empty()) {
        pose.translate(Eigen::Vector3d(0.5 * yard.parkingLength, 0.5 * yard.parkingWidth, 0.0));
        return pose;
    }
    std::istringstream in(text);
    double x = 0, y = 0, yaw = 0;
    char comma1 = 0, comma2 = 0;
    if (!(in >> x >> comma1 >> y >> comma2 >> yaw) || comma1 != ',' || comma2 != ',' || !(in >> std::ws).eof() ||
        !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(yaw))
        throw InputError("--truck-pose expects X,Y,YAW (metres, metres, degrees), e.g. 4,2.25,0, not '" + text + "'");
    pose.translate(Eigen::Vector3d(x, y, 0.0));
    pose.rotate(Eigen::AngleAxisd(yaw * M_PI / 180.0, Eigen::Vector3d::UnitZ()));
    return pose;
}

// The truth's key points in the world, and the box's sizes from them.
TruckTruth meshTruckTruth(const std::filesystem::path& path, const Eigen::Isometry3d& pose) {
    const std::string source = path.string();
    const nlohmann::json document = readJsonFile(path, "truck truth file");
    return guardJsonRead(source, [&] {
        const auto keypoints = document.find("keypoints");
        if (keypoints == document.end() || !keypoints->is_array() || keypoints->size() != 8)
            throw InputError(source + ": field 'keypoints' must hold 8 points [x, y, z], K1..K8");
        TruckTruth truth;
        for (std::size_t i = 0; i < 8; ++i) {
            const auto& point = (*keypoints)[i];
            if (!point.is_array() || point.size() != 3)
                throw InputError(source + ": field 'keypoints' point " + std::to_string(i + 1) + " must be [x, y, z]");
            const Eigen::Vector3d local(point[0].get<double>(), point[1].get<double>(), point[2].get<double>());
            if (!local.allFinite()) throw InputError(source + ": field 'keypoints' point " + std::to_string(i + 1) + " is not finite");
            truth.keyPoints[i] = pose * local;
        }
        const auto& k = truth.keyPoints;
        truth.length = (k[0] - k[3]).norm();
        truth.width = (k[0] - k[1]).norm();
        truth.height = (k[4] - k[0]).norm();
        Eigen::Vector3d forward = k[0] - k[3];
        forward.z() = 0.0;
        if (truth.length <= 0.0 || truth.width <= 0.0 || truth.height <= 0.0 || forward.norm() < 1e-9)
            throw InputError(source + ": field 'keypoints' does not describe a box (K1..K8: front-left-bottom, "
                             "front-right-bottom, rear-right-bottom, rear-left-bottom, then the top four)");
        truth.forward = forward.normalized();
        return truth;
    });
}

}  // namespace

MeshTruck loadMeshTruck(const std::filesystem::path& mesh, const std::vector<std::string>& hiddenNodes,
                        const std::string& pose, const std::filesystem::path& truth, const YardSettings& yard) {
    // The cheap checks first: a mistyped pose or truth file is named before the mesh is read.
    MeshTruck truck;
    truck.pose = parkingPose(pose, yard);
    if (!truth.empty()) truck.truth = meshTruckTruth(truth, truck.pose);
    truck.mesh = loadGltfMesh(mesh, hiddenNodes);
    return truck;
}

LoadingBay makeLoadingBay(std::uint64_t seed, const MeshTruck& truck) {
    LoadingBay bay;
    bay.platformFromWorld = platformFromWorldOf(bay.scanner, bay.headingDegrees);
    // The clutter is placed by a generated truck's size (a person beside its near side, a
    // pallet at an end); a mesh truck's bay has none.
    bay.yard.clutter = false;
    std::mt19937_64 random(seed);
    bay.scene = makeEmptyYard(bay.yard, random);
    TriangleMesh parked = truck.mesh;
    parked.transform(truck.pose);
    bay.scene.mesh.append(parked);
    bay.scene.pose = truck.pose;
    bay.hasTruck = true;
    bay.truthKnown = truck.truth.has_value();
    if (truck.truth) bay.scene.truth = *truck.truth;
    return bay;
}

TriangleMesh platformFrameMesh(const LoadingBay& bay) {
    TriangleMesh mesh = bay.scene.mesh;
    mesh.transform(bay.platformFromWorld);
    return mesh;
}

Site commissionSite(const LoadingBay& bay, std::uint64_t seed) {
    std::mt19937_64 random(seed);
    YardSettings cleared = bay.yard;  // the engineer clears the bay before commissioning it
    cleared.clutter = false;
    const TruckScene empty = makeEmptyYard(cleared, random);
    ScannerSettings fine = bay.scanner;  // the site set-up's slow, dense sweep
    fine.thetaStepDegrees = 0.1;
    fine.phiStepDegrees = 0.1;
    const Cloud scene = scanScene(empty, fine, bay.platformFromWorld, seed);
    SiteSetupRequest request;
    request.fit.nominalRadius = bay.yard.reflectorRadius;
    request.cropLowest = bay.yard.cropLowest;
    request.cropHighest = bay.yard.cropHighest;
    for (std::size_t i = 0; i < 4; ++i) {
        const Eigen::Vector3d centre = bay.platformFromWorld * empty.reflectorCentres[i];
        request.boards[i] = SelectionRegion::box(centre - Eigen::Vector3d::Constant(0.5), centre + Eigen::Vector3d::Constant(0.5));
    }
    return setUpSite(scene, request).site;
}

}  // namespace wltcl::core
