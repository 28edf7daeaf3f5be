#include "wltcl/core/simulation/loading_bay.h"

#include <random>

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
