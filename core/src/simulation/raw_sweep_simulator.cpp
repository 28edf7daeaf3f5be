#include "wltcl/core/simulation/raw_sweep_simulator.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace wltcl::core {
namespace {

constexpr double kDegrees = M_PI / 180.0;

// Platform angle (degrees) at time t of a trapezoidal move: ramp, cruise, ramp.
double platformAngleAt(double t, const RawScanSettings& s) {
    const double v = s.speedDegreesPerSecond, a = v / s.rampSeconds;
    const double rampAngle = 0.5 * v * s.rampSeconds;
    const double cruiseTime = (s.sweepDegrees - 2 * rampAngle) / v;
    if (t <= 0) return s.startDegrees;
    if (t < s.rampSeconds) return s.startDegrees + 0.5 * a * t * t;
    if (t < s.rampSeconds + cruiseTime) return s.startDegrees + rampAngle + v * (t - s.rampSeconds);
    const double u = std::min(t - s.rampSeconds - cruiseTime, s.rampSeconds);
    return s.startDegrees + rampAngle + v * cruiseTime + v * u - 0.5 * a * u * u;
}

}  // namespace

RawSweep simulateRawSweep(const RayCaster& caster, const TriangleMesh&, const RawScanSettings& s,
                          const LidarMounting& truth, std::uint64_t seed) {
    std::mt19937_64 random(seed);
    std::normal_distribution<double> noise(0.0, s.rangeNoise);
    const double duration = 2 * s.rampSeconds + (s.sweepDegrees - s.speedDegreesPerSecond * s.rampSeconds) / s.speedDegreesPerSecond;
    const double period = 1.0 / s.scanFrequencyHz;
    const Eigen::Matrix3d rotation = truth.rotationMatrix();
    RawSweep sweep;
    for (double t = 0; t <= duration + 1e-9; t += s.anglePeriodMs / 1000.0)
        sweep.angles.push_back({static_cast<std::uint64_t>(std::llround(t * 1e6)), platformAngleAt(t, s) * kDegrees});
    std::uint32_t line = 0;
    for (double lineStart = 0; lineStart + period <= duration; lineStart += period, ++line) {
        for (double theta = s.thetaStartDegrees; theta <= s.thetaEndDegrees + 1e-9; theta += s.thetaStepDegrees) {
            // The mirror turns once per period; a sample's time follows its azimuth.
            const double t = lineStart + period * (theta / 360.0);
            const Eigen::Matrix3d q = platformRotation(platformAngleAt(t, s) * kDegrees);
            const Eigen::Vector3d origin = q * truth.translation;
            const Eigen::Vector3d direction = q * rotation * lidarPoint(1.0, theta * kDegrees);
            const RayHit hit = caster.cast(origin.cast<float>(), direction.cast<float>(), 0.05f,
                                           static_cast<float>(s.maximumRange));
            RawSample sample;
            sample.timeUs = static_cast<std::uint64_t>(std::llround(t * 1e6));
            sample.theta = static_cast<float>(theta * kDegrees);
            sample.line = line;
            const double jitter = noise(random);
            if (hit.hit) {
                const double range = std::round((hit.distance + jitter) / s.rangeQuantisation) * s.rangeQuantisation;
                sample.range = static_cast<float>(range);
                sample.intensity = 120;
            }
            sweep.samples.push_back(sample);
        }
    }
    return sweep;
}

TriangleMesh calibrationBoards(int boards, std::uint64_t seed, bool lyingFlat) {
    std::mt19937_64 random(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    TriangleMesh mesh;
    for (int b = 0; b < boards; ++b) {
        const double azimuth = 2 * M_PI * (b + 0.3 * unit(random)) / boards;
        const double distance = 1.6 + 1.6 * unit(random);
        const double height = -0.6 + 1.2 * unit(random);
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.translate(Eigen::Vector3d(distance * std::cos(azimuth), height, distance * std::sin(azimuth)));
        // The board's thin axis (local z) faces the platform, then turns by some yaw and tilt.
        const Eigen::Vector3d facing = -Eigen::Vector3d(std::cos(azimuth), 0, std::sin(azimuth));
        Eigen::Matrix3d axes;
        axes.col(2) = facing;
        axes.col(1) = Eigen::Vector3d::UnitY();
        axes.col(0) = axes.col(1).cross(axes.col(2));
        pose.rotate(axes);
        if (lyingFlat) {
            pose.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
        } else {
            pose.rotate(Eigen::AngleAxisd((unit(random) - 0.5) * 0.8, Eigen::Vector3d::UnitY()));
            pose.rotate(Eigen::AngleAxisd((unit(random) - 0.5) * 0.8, Eigen::Vector3d::UnitX()));
        }
        mesh.addBox(pose, Eigen::Vector3d(1.0, 1.0, 0.01), Material::Paint, static_cast<std::uint16_t>(b + 1));
    }
    return mesh;
}

std::vector<SelectionRegion> boxesAroundBoards(const TriangleMesh& boards, int count, double halfSize) {
    std::vector<SelectionRegion> regions;
    for (int b = 1; b <= count; ++b) {
        Eigen::Vector3d centre = Eigen::Vector3d::Zero();
        int corners = 0;
        for (std::size_t t = 0; t < boards.triangles.size(); ++t)
            if (boards.parts[t] == b)
                for (int k = 0; k < 3; ++k, ++corners) centre += boards.vertices[boards.triangles[t][k]].cast<double>();
        centre /= std::max(1, corners);
        regions.push_back(SelectionRegion::box(centre - Eigen::Vector3d::Constant(halfSize), centre + Eigen::Vector3d::Constant(halfSize)));
    }
    return regions;
}

}  // namespace wltcl::core
