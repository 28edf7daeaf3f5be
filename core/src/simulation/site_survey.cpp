#include "wltcl/core/simulation/site_survey.h"

#include <cmath>
#include <random>

#include "wltcl/core/geometry/cloud_transform.h"
#include "wltcl/core/simulation/ray_caster.h"

namespace wltcl::core {
namespace {

constexpr double kDegrees = M_PI / 180.0;

double uniform(std::mt19937_64& random, double low, double high) {
    return std::uniform_real_distribution<double>(low, high)(random);
}

// Beam and platform angle (degrees) of the ray towards `direction`, on the beam side whose
// platform angle is nearest `nearPhi` (both representations reach every direction).
std::pair<double, double> anglesTowards(const ScannerSettings& scanner, const Eigen::Vector3d& direction,
                                        double nearPhi) {
    const Eigen::Vector3d d = direction.normalized();
    const double theta = std::acos(std::clamp(d.z(), -1.0, 1.0)) / kDegrees;
    const double phi = std::atan2(d.y(), d.x()) / kDegrees - scanner.headingDegrees;
    auto nearest = [&](double angle) { return nearPhi + std::remainder(angle - nearPhi, 360.0); };
    const double front = nearest(phi), back = nearest(phi + 180.0);
    if (std::abs(front - nearPhi) <= std::abs(back - nearPhi)) return {theta, front};
    return {360.0 - theta, back};
}

// A stray reflective object in the box around a board, as a site has them: reflective tape on
// the ground or a small sign on a post, a few decimetres from the board.
void addStrayReflector(TriangleMesh& mesh, const Eigen::Vector3d& board, double radius, std::mt19937_64& random) {
    const double bearing = uniform(random, 0.0, 2.0 * M_PI);
    const Eigen::Vector3d away(std::cos(bearing), std::sin(bearing), 0.0);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    if (uniform(random, 0.0, 1.0) < 0.5) {
        // Tape lying across the bearing (within 30 deg), its nearest end 5-20 cm off the board's edge.
        const double length = uniform(random, 0.25, 0.5), tilt = uniform(random, -M_PI / 6, M_PI / 6);
        const double gap = uniform(random, 0.05, 0.2) + 0.5 * length * std::abs(std::sin(tilt)) + 0.025;
        pose.translate(board + (radius + gap) * away + Eigen::Vector3d(0, 0, 0.003));
        pose.rotate(Eigen::AngleAxisd(bearing + M_PI / 2 + tilt, Eigen::Vector3d::UnitZ()));
        mesh.addBox(pose, {length, 0.05, 0.006}, Material::Reflector);
    } else {
        pose.translate(board + (radius + uniform(random, 0.1, 0.25)) * away + Eigen::Vector3d(0, 0, 0.25));
        pose.rotate(Eigen::AngleAxisd(bearing, Eigen::Vector3d::UnitZ()));
        mesh.addBox(pose, {0.01, uniform(random, 0.15, 0.3), 0.2}, Material::Reflector);
    }
}

// The box an engineer drags around a board: roughly a metre wide, not centred on it.
SelectionRegion engineerBox(const Eigen::Vector3d& centre, std::mt19937_64& random) {
    Eigen::Vector3d low, high;
    for (int axis = 0; axis < 3; ++axis) {
        const double half = uniform(random, 0.45, 0.6), offset = uniform(random, -0.12, 0.12);
        low[axis] = centre[axis] + offset - half;
        high[axis] = centre[axis] + offset + half;
    }
    return SelectionRegion::box(low, high);
}

}  // namespace

ScannerSettings detailSweepAround(const ScannerSettings& scanner, const Eigen::Vector3d& worldPoint, double reach,
                                  double stepDegrees) {
    const Eigen::Vector3d towards = worldPoint - scanner.position;
    const double centrePhi = std::remainder(std::atan2(towards.y(), towards.x()) / kDegrees - scanner.headingDegrees, 360.0);
    const double sidePhi = centrePhi < 0.0 ? centrePhi + 180.0 : centrePhi;  // the platform turns 0-180
    double thetaLow = 1e9, thetaHigh = -1e9, phiLow = 1e9, phiHigh = -1e9;
    for (int i = 0; i <= 32; ++i) {
        const double bearing = 2.0 * M_PI * i / 32.0;
        const Eigen::Vector3d spot = worldPoint + (i == 32 ? 0.0 : reach) * Eigen::Vector3d(std::cos(bearing), std::sin(bearing), 0.0);
        const auto [theta, phi] = anglesTowards(scanner, spot - scanner.position, sidePhi);
        thetaLow = std::min(thetaLow, theta);
        thetaHigh = std::max(thetaHigh, theta);
        phiLow = std::min(phiLow, phi);
        phiHigh = std::max(phiHigh, phi);
    }
    ScannerSettings detail = scanner;
    detail.thetaStartDegrees = std::max(scanner.thetaStartDegrees, thetaLow);
    detail.thetaEndDegrees = std::min(scanner.thetaEndDegrees, thetaHigh);
    detail.phiStartDegrees = phiLow;
    detail.phiEndDegrees = phiHigh;
    detail.thetaStepDegrees = stepDegrees;
    detail.phiStepDegrees = stepDegrees;
    return detail;
}

SiteSurvey makeSiteSurvey(std::uint64_t seed, const SiteSurveySettings& settings) {
    SiteSurvey survey;
    std::mt19937_64 placeRandom(seed ^ 0x9E3779B97F4A7C15ull), random(seed);
    YardSettings wide;
    wide.population = TruckPopulation::Wide;
    survey.yard = sceneYard(wide, placeRandom);
    survey.scanner = sceneScanner(survey.yard, ScannerSettings{}, placeRandom);
    survey.platformFromWorld = platformFromWorldOf(survey.scanner, survey.scanner.headingDegrees);
    survey.yard.boardThickness = uniform(placeRandom, 0.0, 1.0) < 0.25 ? 0.0 : uniform(placeRandom, 0.003, 0.012);
    survey.yard.boardEdgeReflective = uniform(placeRandom, 0.0, 1.0) < 0.5;
    survey.yard.clutter = false;  // the engineer clears the bay; stray reflectors come from strayShare
    survey.bay = makeEmptyYard(survey.yard, random);
    for (std::size_t i = 0; i < 4; ++i) {
        const Eigen::Vector3d& centre = survey.bay.reflectorCentres[i];
        survey.stray[i] = uniform(random, 0.0, 1.0) < settings.strayShare;
        if (survey.stray[i]) addStrayReflector(survey.bay.mesh, centre, survey.yard.reflectorRadius, random);
        survey.trueCentres[i] = survey.platformFromWorld * centre;
    }
    for (std::size_t i = 0; i < 4; ++i) survey.boxes[i] = engineerBox(survey.trueCentres[i], random);

    const RayCaster caster(survey.bay.mesh);
    Cloud world = scanSweep(caster, survey.bay.mesh, survey.scanner, seed);
    if (settings.detailSweeps)
        for (std::size_t i = 0; i < 4; ++i) {
            const ScannerSettings detail = detailSweepAround(survey.scanner, survey.bay.reflectorCentres[i],
                                                             settings.detailReach, settings.detailStepDegrees);
            world += scanSweep(caster, survey.bay.mesh, detail, seed * 31 + i + 1);
        }
    survey.cloud = transformCloud(world, survey.platformFromWorld);
    return survey;
}

}  // namespace wltcl::core
