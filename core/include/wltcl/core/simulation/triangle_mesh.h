#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace wltcl::core {

// Surface materials of the synthetic yard; each gives the scanner model an RSSI range.
enum class Material : std::uint8_t {
    Asphalt,
    Paint,
    Metal,
    Wood,
    Rubber,
    Glass,
    Tarp,
    Cargo,
    Reflector,
};

// Triangles with one material each, in metres. The scene the scanner model casts rays into.
struct TriangleMesh {
    std::vector<Eigen::Vector3f> vertices;
    std::vector<Eigen::Matrix<std::uint32_t, 3, 1>> triangles;
    std::vector<Material> materials;  // per triangle
    std::vector<std::uint16_t> parts; // per triangle: a caller-defined part id (0 = none)

    void append(const TriangleMesh& other);
    // Moves every vertex by `pose` (e.g. from the world into the platform frame).
    void transform(const Eigen::Isometry3d& pose);
    void addTriangle(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c,
                     Material material, std::uint16_t part);
    // An oriented box: pose maps the box frame (centred, axis-aligned, size extents) to the
    // world.
    void addBox(const Eigen::Isometry3d& pose, const Eigen::Vector3d& size, Material material,
                std::uint16_t part = 0);
    // A cylinder along the pose's y axis (a wheel), as a prism with `sides` faces.
    void addCylinder(const Eigen::Isometry3d& pose, double radius, double width, Material material,
                     std::uint16_t part = 0, int sides = 24);
    // A flat disc facing the pose's z axis (a reflective board).
    void addDisc(const Eigen::Isometry3d& pose, double radius, Material material,
                 std::uint16_t part = 0, int sides = 32);
};

}  // namespace wltcl::core
