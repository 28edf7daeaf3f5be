#include "wltcl/core/world_frame/site_setup.h"

#include <cmath>

#include "wltcl/core/common/input_error.h"

namespace wltcl::core {

SiteSetupResult setUpSite(const Cloud& scene, const SiteSetupRequest& request) {
    if (!(request.cropHighest > request.cropLowest))
        throw InputError("the crop ceiling (" + std::to_string(request.cropHighest) + " m) must be above its floor (" +
                         std::to_string(request.cropLowest) + " m)");
    SiteSetupResult result;
    Site& site = result.site;
    for (std::size_t i = 0; i < 4; ++i) {
        const SelectionRegion& region = request.boards[i];
        const ReflectorFit fit = fitReflector(scene, region, request.fit, "P" + std::to_string(i + 1));
        result.fits[i] = fit;
        if (region.kind == SelectionRegion::Kind::Box)
            site.reflectorBoxes[i] = {region.low.x(), region.low.y(), region.low.z(), region.high.x(), region.high.y(), region.high.z()};
        site.reflectorCentres[i] = fit.centre;
        site.reflectorPoints[i] = fit.pointCount;
        site.reflectorUncertainty[i] = fit.uncertainty;
        site.warnings.insert(site.warnings.end(), fit.warnings.begin(), fit.warnings.end());
    }
    result.frame = buildWorldFrame(site.reflectorCentres, request.fit.sensorOrigin, site.reflectorUncertainty);
    site.warnings.insert(site.warnings.end(), result.frame.warnings.begin(), result.frame.warnings.end());
    site.worldFromPlatform = result.frame.worldFromPlatform;
    site.parkingArea = {result.frame.parkingLength, result.frame.parkingWidth, request.cropLowest, request.cropHighest};
    site.calibrationId = request.calibrationId;
    site.created = utcNow();
    return result;
}

SiteSetupResult setUpSite(const Cloud& viewScene, const SiteSetupRequest& request, const Eigen::Isometry3d& viewFromPlatform) {
    SiteSetupResult result = setUpSite(viewScene, request);
    Site& site = result.site;
    const Eigen::Isometry3d platformFromView = viewFromPlatform.inverse();
    for (auto& centre : site.reflectorCentres) centre = platformFromView * centre;
    for (auto& fit : result.fits) {
        fit.centre = platformFromView * fit.centre;
        fit.normal = platformFromView.linear() * fit.normal;
    }
    site.reflectorBoxes = {};  // boxes drawn in the view frame mean nothing in the platform frame
    site.worldFromPlatform = site.worldFromPlatform * viewFromPlatform;
    result.frame.worldFromPlatform = site.worldFromPlatform;
    result.frame.platformFromWorld = site.worldFromPlatform.inverse();
    return result;
}

Eigen::Isometry3d zUpFromPlatform() {
    Eigen::Isometry3d turn = Eigen::Isometry3d::Identity();
    turn.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
    return turn;
}

std::vector<std::size_t> pointsInRegion(const Cloud& cloud, const SelectionRegion& region) {
    std::vector<std::size_t> inside;
    for (std::size_t i = 0; i < cloud.size(); ++i)
        if (region.contains(cloud[i].getVector3fMap().cast<double>())) inside.push_back(i);
    return inside;
}

}  // namespace wltcl::core
