#pragma once

#include <cstdint>
#include <memory>

#include <Eigen/Core>

#include "wltcl/core/simulation/triangle_mesh.h"

namespace wltcl::core {

struct RayHit {
    bool hit = false;
    float distance = 0.0f;
    Eigen::Vector3f normal = Eigen::Vector3f::Zero();  // unit geometric normal
    std::uint32_t triangle = 0;
};

// First-hit ray casting into a triangle mesh with Embree 3. Build once per scene; cast() is
// thread-safe. Debian's Embree has ray masks on, so every ray carries mask 0xFFFFFFFF
// (../shared/docs/simulation.md).
class RayCaster {
public:
    explicit RayCaster(const TriangleMesh& mesh);
    ~RayCaster();
    RayCaster(const RayCaster&) = delete;
    RayCaster& operator=(const RayCaster&) = delete;

    RayHit cast(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction, float nearest,
                float farthest) const;

private:
    struct Scene;
    std::unique_ptr<Scene> scene_;
};

}  // namespace wltcl::core
