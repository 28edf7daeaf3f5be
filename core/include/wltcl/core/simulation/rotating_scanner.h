#pragma once

#include <cstdint>
#include <functional>

#include <Eigen/Core>

#include "wltcl/core/common/point_types.h"
#include "wltcl/core/simulation/ray_caster.h"

namespace wltcl::core {

// The rotating 2-D LiDAR of the paper, in the world frame: a vertical scan line (theta = 0 up,
// the blind sector around it) turned about the vertical axis by the platform angle phi
// (../shared/docs/simulation.md). Defaults: Lakibeam 1 at 0.25 deg, platform 0-180 deg in 0.3
// deg steps, 3.3 m up, 10 mm range noise, 1 mm quantisation, 1 % dropouts.
struct ScannerSettings {
    Eigen::Vector3d position{8.0, 6.0, 3.3};
    double headingDegrees = 0.0;  // platform angle 0 direction about z
    double thetaStartDegrees = 45.0;
    double thetaEndDegrees = 315.0;
    double thetaStepDegrees = 0.25;
    double phiStartDegrees = 0.0;
    double phiEndDegrees = 180.0;
    double phiStepDegrees = 0.3;
    double rangeNoise = 0.010;
    double rangeQuantisation = 0.001;
    double dropoutProbability = 0.01;
    double minimumRange = 0.05;
    double maximumRange = 25.0;
};

struct ScanHit {
    Eigen::Vector3f point;
    Eigen::Vector3f normal;
    std::uint32_t triangle;
};

// Decides per hit whether the point is kept (crops, missing faces, uneven density).
using HitFilter = std::function<bool(const ScanHit&, std::uint64_t randomBits)>;

// RSSI (0..255) the Lakibeam reports for a material at an incidence angle.
float intensityOf(Material material, double cosIncidence, std::uint64_t randomBits);

// Casts every ray of one sweep and returns the kept points with intensity. Deterministic for a
// seed, whatever the thread count.
Cloud scanSweep(const RayCaster& caster, const TriangleMesh& mesh, const ScannerSettings& settings,
                std::uint64_t seed, const HitFilter& keep = {});

}  // namespace wltcl::core
