#include "wltcl/core/simulation/triangle_mesh.h"

#include <cmath>

namespace wltcl::core {

void TriangleMesh::transform(const Eigen::Isometry3d& pose) {
    const Eigen::Isometry3f single = pose.cast<float>();
    for (auto& vertex : vertices) vertex = single * vertex;
}

void TriangleMesh::append(const TriangleMesh& other) {
    const auto offset = static_cast<std::uint32_t>(vertices.size());
    vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
    for (const auto& t : other.triangles)
        triangles.emplace_back(t.x() + offset, t.y() + offset, t.z() + offset);
    materials.insert(materials.end(), other.materials.begin(), other.materials.end());
    parts.insert(parts.end(), other.parts.begin(), other.parts.end());
}

void TriangleMesh::addTriangle(const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                               const Eigen::Vector3f& c, Material material, std::uint16_t part) {
    const auto base = static_cast<std::uint32_t>(vertices.size());
    vertices.push_back(a);
    vertices.push_back(b);
    vertices.push_back(c);
    triangles.emplace_back(base, base + 1, base + 2);
    materials.push_back(material);
    parts.push_back(part);
}

void TriangleMesh::addBox(const Eigen::Isometry3d& pose, const Eigen::Vector3d& size,
                          Material material, std::uint16_t part) {
    Eigen::Vector3f corner[8];
    for (int i = 0; i < 8; ++i) {
        const Eigen::Vector3d local(((i & 1) ? 0.5 : -0.5) * size.x(), ((i & 2) ? 0.5 : -0.5) * size.y(),
                                    ((i & 4) ? 0.5 : -0.5) * size.z());
        corner[i] = (pose * local).cast<float>();
    }
    static const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                    {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& f : faces) {
        addTriangle(corner[f[0]], corner[f[1]], corner[f[2]], material, part);
        addTriangle(corner[f[0]], corner[f[2]], corner[f[3]], material, part);
    }
}

void TriangleMesh::addCylinder(const Eigen::Isometry3d& pose, double radius, double width,
                               Material material, std::uint16_t part, int sides) {
    // Explicit return type: an Eigen expression returned by value would reference a dead temporary.
    auto rim = [&](int i, double y) -> Eigen::Vector3f {
        const double a = 2.0 * M_PI * i / sides;
        return (pose * Eigen::Vector3d(radius * std::cos(a), y, radius * std::sin(a))).cast<float>();
    };
    const Eigen::Vector3f left = (pose * Eigen::Vector3d(0, -0.5 * width, 0)).cast<float>();
    const Eigen::Vector3f right = (pose * Eigen::Vector3d(0, 0.5 * width, 0)).cast<float>();
    for (int i = 0; i < sides; ++i) {
        const int j = (i + 1) % sides;
        addTriangle(rim(i, -0.5 * width), rim(j, -0.5 * width), rim(j, 0.5 * width), material, part);
        addTriangle(rim(i, -0.5 * width), rim(j, 0.5 * width), rim(i, 0.5 * width), material, part);
        addTriangle(left, rim(j, -0.5 * width), rim(i, -0.5 * width), material, part);
        addTriangle(right, rim(i, 0.5 * width), rim(j, 0.5 * width), material, part);
    }
}

void TriangleMesh::addDisc(const Eigen::Isometry3d& pose, double radius, Material material,
                           std::uint16_t part, int sides) {
    const Eigen::Vector3f centre = (pose * Eigen::Vector3d::Zero()).cast<float>();
    for (int i = 0; i < sides; ++i) {
        const double a = 2.0 * M_PI * i / sides, b = 2.0 * M_PI * (i + 1) / sides;
        addTriangle(centre,
                    (pose * Eigen::Vector3d(radius * std::cos(a), radius * std::sin(a), 0)).cast<float>(),
                    (pose * Eigen::Vector3d(radius * std::cos(b), radius * std::sin(b), 0)).cast<float>(),
                    material, part);
    }
}

}  // namespace wltcl::core
