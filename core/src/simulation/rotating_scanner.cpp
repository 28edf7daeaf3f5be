#include "wltcl/core/simulation/rotating_scanner.h"

#include <cmath>
#include <random>
#include <vector>

namespace wltcl::core {
namespace {

constexpr double kDegrees = M_PI / 180.0;

struct IntensityRange {
    float low, high;
};

IntensityRange rangeOf(Material material) {
    switch (material) {
        case Material::Asphalt: return {15, 40};
        case Material::Paint: return {60, 130};
        case Material::Metal: return {50, 110};
        case Material::Wood: return {40, 90};
        case Material::Rubber: return {10, 25};
        case Material::Glass: return {5, 20};
        case Material::Tarp: return {30, 70};
        case Material::Cargo: return {35, 80};
        case Material::Reflector: return {225, 255};
    }
    return {0, 0};
}

}  // namespace

float intensityOf(Material material, double cosIncidence, std::uint64_t randomBits) {
    const auto [low, high] = rangeOf(material);
    const double u = static_cast<double>(randomBits & 0xFFFF) / 65535.0;
    double value = low + u * (high - low);
    // Retro-reflectors return strongly at any angle; diffuse surfaces fall off with incidence.
    if (material != Material::Reflector) value *= 0.5 + 0.5 * std::abs(cosIncidence);
    return static_cast<float>(std::round(value));
}

Cloud scanSweep(const RayCaster& caster, const TriangleMesh& mesh, const ScannerSettings& s,
                std::uint64_t seed, const HitFilter& keep) {
    const int phiSteps = static_cast<int>(std::floor((s.phiEndDegrees - s.phiStartDegrees) / s.phiStepDegrees + 1e-9)) + 1;
    const int thetaSteps = static_cast<int>(std::floor((s.thetaEndDegrees - s.thetaStartDegrees) / s.thetaStepDegrees + 1e-9)) + 1;
    std::vector<Cloud> lines(static_cast<std::size_t>(phiSteps));
    const Eigen::Vector3f origin = s.position.cast<float>();

#pragma omp parallel for schedule(dynamic, 4)
    for (int line = 0; line < phiSteps; ++line) {
        std::mt19937_64 random(seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(line));
        std::normal_distribution<double> noise(0.0, s.rangeNoise);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        const double phi = (s.phiStartDegrees + line * s.phiStepDegrees + s.headingDegrees) * kDegrees;
        Cloud& points = lines[static_cast<std::size_t>(line)];
        for (int sample = 0; sample < thetaSteps; ++sample) {
            const double theta = (s.thetaStartDegrees + sample * s.thetaStepDegrees) * kDegrees;
            const Eigen::Vector3f direction(static_cast<float>(std::sin(theta) * std::cos(phi)),
                                            static_cast<float>(std::sin(theta) * std::sin(phi)),
                                            static_cast<float>(std::cos(theta)));
            const RayHit hit = caster.cast(origin, direction, static_cast<float>(s.minimumRange),
                                           static_cast<float>(s.maximumRange));
            const double draw = unit(random);
            const double jitter = noise(random);
            const std::uint64_t bits = random();
            if (!hit.hit || draw < s.dropoutProbability) continue;
            double range = hit.distance + jitter;
            range = std::round(range / s.rangeQuantisation) * s.rangeQuantisation;
            if (range < s.minimumRange || range > s.maximumRange) continue;
            const ScanHit scanHit{origin + static_cast<float>(range) * direction, hit.normal, hit.triangle};
            if (keep && !keep(scanHit, bits >> 16)) continue;
            Point point;
            point.x = scanHit.point.x();
            point.y = scanHit.point.y();
            point.z = scanHit.point.z();
            point.intensity = intensityOf(mesh.materials[hit.triangle], hit.normal.dot(direction), bits);
            points.push_back(point);
        }
    }
    Cloud cloud;
    std::size_t total = 0;
    for (const auto& line : lines) total += line.size();
    cloud.reserve(total);
    for (const auto& line : lines) cloud.insert(cloud.end(), line.begin(), line.end());
    cloud.width = static_cast<std::uint32_t>(cloud.size());
    cloud.height = 1;
    return cloud;
}

}  // namespace wltcl::core
