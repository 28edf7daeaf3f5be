#include "synthetic_clouds.h"

#include <algorithm>

namespace wltcl::testing {
namespace {

void addGrid(core::Cloud& cloud, const Eigen::Vector3d& origin, const Eigen::Vector3d& u,
             const Eigen::Vector3d& v, double spacing, std::normal_distribution<double>& noise,
             std::mt19937_64& random) {
    const int nu = static_cast<int>(u.norm() / spacing) + 1;
    const int nv = static_cast<int>(v.norm() / spacing) + 1;
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
            const Eigen::Vector3d p = origin + u * (static_cast<double>(i) / std::max(1, nu - 1)) +
                                      v * (static_cast<double>(j) / std::max(1, nv - 1));
            core::Point point;
            point.x = static_cast<float>(p.x() + noise(random));
            point.y = static_cast<float>(p.y() + noise(random));
            point.z = static_cast<float>(p.z() + noise(random));
            point.intensity = 80.0f;
            cloud.push_back(point);
        }
}

}  // namespace

core::Cloud sampleOpenBox(const OpenBox& b, std::uint64_t seed) {
    std::mt19937_64 random(seed);
    std::normal_distribution<double> noise(0.0, b.noise > 0 ? b.noise : 1e-12);
    core::Cloud cloud;
    const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(), Z = Eigen::Vector3d::UnitZ();
    // floor (top face) and the floor slab's edge below the outer fences
    addGrid(cloud, {0, 0, b.floor}, b.length * X, b.width * Y, b.spacing, noise, random);
    for (double side : {0.0, 1.0}) {
        const double inner = side * b.width, outer = side > 0 ? b.width + b.wall : -b.wall;
        addGrid(cloud, {0, inner, b.floor}, b.length * X, b.height * Z, b.spacing, noise, random);
        if (b.wall > 0)  // the outer face, down over the floor slab's edge
            addGrid(cloud, {-b.wall, outer, b.floor - 0.1}, (b.length + 2 * b.wall) * X,
                    (b.height + 0.1) * Z, b.spacing, noise, random);
    }
    addGrid(cloud, {b.length, 0, b.floor}, b.width * Y, b.height * Z, b.spacing, noise, random);
    if (b.cab)
        addGrid(cloud, {b.length + 0.6, -b.wall, 0.6}, (b.width + 2 * b.wall) * Y, 2.0 * Z, b.spacing,
                noise, random);
    cloud.width = static_cast<std::uint32_t>(cloud.size());
    cloud.height = 1;
    return cloud;
}

std::array<Eigen::Vector3d, 8> openBoxKeyPoints(const OpenBox& b) {
    const double top = b.floor + b.height;
    // front = +x (cab), left = +y when facing +x
    return {Eigen::Vector3d(b.length, b.width, b.floor), Eigen::Vector3d(b.length, 0, b.floor),
            Eigen::Vector3d(0, 0, b.floor),              Eigen::Vector3d(0, b.width, b.floor),
            Eigen::Vector3d(b.length, b.width, top),     Eigen::Vector3d(b.length, 0, top),
            Eigen::Vector3d(0, 0, top),                  Eigen::Vector3d(0, b.width, top)};
}

core::Cloud transformed(const core::Cloud& cloud, const Eigen::Isometry3d& motion) {
    core::Cloud result = cloud;
    for (auto& point : result) {
        const Eigen::Vector3d p = motion * Eigen::Vector3d(point.x, point.y, point.z);
        point.x = static_cast<float>(p.x());
        point.y = static_cast<float>(p.y());
        point.z = static_cast<float>(p.z());
    }
    return result;
}

core::Cloud shuffled(const core::Cloud& cloud, std::uint64_t seed) {
    core::Cloud result = cloud;
    std::mt19937_64 random(seed);
    std::shuffle(result.begin(), result.end(), random);
    return result;
}

core::Point pointAt(double x, double y, double z, float intensity) {
    core::Point point;
    point.x = static_cast<float>(x);
    point.y = static_cast<float>(y);
    point.z = static_cast<float>(z);
    point.intensity = intensity;
    return point;
}

core::Cloud horizontalPatch(double size, double spacing, double height) {
    core::Cloud cloud;
    for (double x = 0; x <= size + 1e-9; x += spacing)
        for (double y = 0; y <= size + 1e-9; y += spacing) cloud.push_back(pointAt(x, y, height));
    return cloud;
}

}  // namespace wltcl::testing
