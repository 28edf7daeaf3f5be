#include "wltcl/core/simulation/ray_caster.h"

#include <embree3/rtcore.h>

#include <cstring>
#include <limits>
#include <stdexcept>

namespace wltcl::core {

struct RayCaster::Scene {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
};

RayCaster::RayCaster(const TriangleMesh& mesh) : scene_(std::make_unique<Scene>()) {
    scene_->device = rtcNewDevice(nullptr);
    if (!scene_->device) throw std::runtime_error("Embree: cannot create a device");
    scene_->scene = rtcNewScene(scene_->device);
    RTCGeometry geometry = rtcNewGeometry(scene_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
        mesh.vertices.size()));
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
        std::memcpy(vertices + 3 * i, mesh.vertices[i].data(), 3 * sizeof(float));
    auto* indices = static_cast<std::uint32_t*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(std::uint32_t),
        mesh.triangles.size()));
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
        std::memcpy(indices + 3 * i, mesh.triangles[i].data(), 3 * sizeof(std::uint32_t));
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(scene_->scene, geometry);
    rtcReleaseGeometry(geometry);
    rtcCommitScene(scene_->scene);
}

RayCaster::~RayCaster() {
    if (scene_->scene) rtcReleaseScene(scene_->scene);
    if (scene_->device) rtcReleaseDevice(scene_->device);
}

RayHit RayCaster::cast(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction,
                       float nearest, float farthest) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit query{};
    query.ray.org_x = origin.x();
    query.ray.org_y = origin.y();
    query.ray.org_z = origin.z();
    query.ray.dir_x = direction.x();
    query.ray.dir_y = direction.y();
    query.ray.dir_z = direction.z();
    query.ray.tnear = nearest;
    query.ray.tfar = farthest;
    query.ray.mask = 0xFFFFFFFFu;
    query.ray.flags = 0;
    query.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene_->scene, &context, &query);
    RayHit hit;
    if (query.hit.geomID == RTC_INVALID_GEOMETRY_ID) return hit;
    hit.hit = true;
    hit.distance = query.ray.tfar;
    hit.normal = Eigen::Vector3f(query.hit.Ng_x, query.hit.Ng_y, query.hit.Ng_z).normalized();
    hit.triangle = query.hit.primID;
    return hit;
}

}  // namespace wltcl::core
