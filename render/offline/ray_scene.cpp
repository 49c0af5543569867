#include "render/offline/ray_scene.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace eyetooth {

bool occludesInOfflineRender(const ScenePart& part) {
  if (!part.visible || !part.mesh || part.mesh->indices.empty()) return false;
  if (shadingModelInfo(part.model).blend != BlendMode::Opaque) return false;
  // The cornea is clear (light reaches the iris through it); lash cards are mostly gaps, and
  // their strands are far thinner than a texel of any bake.
  return part.model != ShadingModel::Cornea && part.model != ShadingModel::Eyelashes;
}

struct RayScene::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

namespace {

void embreeError(void*, RTCError code, const char* str) {
  // Errors surface as exceptions from the call sites (rtcGetDeviceError); this only keeps
  // Embree from printing to stdout.
  (void)code;
  (void)str;
}

}  // namespace

void RayScene::filterHit(const ::RTCFilterFunctionNArguments* args) {
  const auto* ctx = static_cast<const FilterContext*>(args->geometryUserPtr);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const int prim = int(RTCHitN_primID(args->hit, args->N, i));
    const glm::vec2 bary(RTCHitN_u(args->hit, args->N, i), RTCHitN_v(args->hit, args->N, i));
    if (!ctx->scene->accept_(ctx->part, prim, bary)) args->valid[i] = 0;  // not a hit: traversal goes on
  }
}

RayScene::RayScene(const SceneParts& scene) : RayScene(scene, occludesInOfflineRender) {}

RayScene::RayScene(const SceneParts& scene, const std::function<bool(const ScenePart&)>& include,
                   const std::function<bool(const ScenePart&)>& filtered, HitFilter accept)
    : accept_(std::move(accept)), impl_(std::make_unique<Impl>()) {
  filterContexts_.resize(scene.parts.size());
  impl_->device = rtcNewDevice("verbose=0");
  if (!impl_->device) throw std::runtime_error("Embree: cannot create a device (" + std::to_string(rtcGetDeviceError(nullptr)) + ")");
  rtcSetDeviceErrorFunction(impl_->device, embreeError, nullptr);
  impl_->scene = rtcNewScene(impl_->device);
  // Robust traversal: no rays slipping between adjacent triangles (watertight), as a
  // texture-space bake shoots rays from every texel, edges included.
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);

  parts_.resize(scene.parts.size());
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  for (size_t i = 0; i < scene.parts.size(); ++i) {
    const ScenePart& sp = scene.parts[i];
    PartGeometry& g = parts_[i];
    g.eye = sp.eye;
    if (!sp.visible || !sp.mesh || sp.mesh->indices.empty() || !include(sp)) continue;
    const MeshData& m = *sp.mesh;
    const glm::mat3 nm = glm::transpose(glm::inverse(glm::mat3(sp.transform)));
    g.positions.resize(m.positions.size());
    g.normals.resize(m.positions.size(), glm::vec3(0, 0, 1));
    for (size_t v = 0; v < m.positions.size(); ++v) {
      g.positions[v] = glm::vec3(sp.transform * glm::vec4(m.positions[v], 1.0f));
      if (v < m.normals.size()) {
        const glm::vec3 n = nm * m.normals[v];
        const float l = glm::length(n);
        g.normals[v] = l > 0.0f ? n / l : glm::vec3(0, 0, 1);
      }
      lo = glm::min(lo, g.positions[v]);
      hi = glm::max(hi, g.positions[v]);
    }
    g.uvs = m.uvs;
    g.indices = m.indices;
    g.included = true;

    RTCGeometry geom = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                           3 * sizeof(float), g.positions.size()));
    auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                              3 * sizeof(unsigned), g.indices.size() / 3));
    if (!vb || !ib) {
      rtcReleaseGeometry(geom);
      throw std::runtime_error("Embree: out of memory for part " + sp.name);
    }
    for (size_t v = 0; v < g.positions.size(); ++v) {
      vb[3 * v] = g.positions[v].x;
      vb[3 * v + 1] = g.positions[v].y;
      vb[3 * v + 2] = g.positions[v].z;
    }
    std::copy(g.indices.begin(), g.indices.end(), ib);
    if (filtered && accept_ && filtered(sp)) {
      filterContexts_[i] = {this, int(i)};
      rtcSetGeometryUserData(geom, &filterContexts_[i]);
      rtcSetGeometryIntersectFilterFunction(geom, filterHit);
      rtcSetGeometryOccludedFilterFunction(geom, filterHit);
    }
    rtcCommitGeometry(geom);
    rtcAttachGeometryByID(impl_->scene, geom, unsigned(i));
    rtcReleaseGeometry(geom);
    triangles_ += g.indices.size() / 3;
  }
  rtcCommitScene(impl_->scene);
  if (const RTCError e = rtcGetDeviceError(impl_->device); e != RTC_ERROR_NONE)
    throw std::runtime_error("Embree: building the scene's BVH failed (error " + std::to_string(int(e)) + ")");
  extent_ = triangles_ ? std::max(glm::length(hi - lo), 1e-6f) : 1.0f;
}

RayScene::~RayScene() = default;

namespace {

inline void setRay(RTCRay& r, const glm::vec3& o, const glm::vec3& d, float tnear, float tfar) {
  r.org_x = o.x;
  r.org_y = o.y;
  r.org_z = o.z;
  r.dir_x = d.x;
  r.dir_y = d.y;
  r.dir_z = d.z;
  r.tnear = tnear;
  r.tfar = tfar;
  r.time = 0.0f;
  r.mask = 0xFFFFFFFFu;
  r.id = 0;
  r.flags = 0;
}

}  // namespace

RayHit RayScene::closestAccepted(const glm::vec3& org, const glm::vec3& dir, float tnear, float tfar, int maxPasses,
                                 const std::function<bool(int part)>& accept) const {
  RayHit out;
  if (triangles_ == 0) return out;
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  // Parts not accepted are passed through by restarting just beyond them (a few at most).
  for (int pass = 0; pass < maxPasses; ++pass) {
    RTCRayHit rh;
    setRay(rh.ray, org, dir, tnear, tfar);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(impl_->scene, &ctx, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return out;
    const int part = int(rh.hit.geomID);
    if (!accept(part)) {
      tnear = rh.ray.tfar * (1.0f + 1e-6f) + extent_ * 1e-7f;
      continue;
    }
    out.part = part;
    out.prim = int(rh.hit.primID);
    out.t = rh.ray.tfar;
    out.bary = {rh.hit.u, rh.hit.v};
    return out;
  }
  return out;
}

RayHit RayScene::intersect(const glm::vec3& org, const glm::vec3& dir, float tnear, float tfar, int skipEye) const {
  return closestAccepted(org, dir, tnear, tfar, 8,
                         [&](int part) { return skipEye < 0 || parts_[size_t(part)].eye != skipEye; });
}

RayHit RayScene::intersectPart(const glm::vec3& org, const glm::vec3& dir, float tnear, float tfar, int part) const {
  if (!includes(part)) return RayHit{};
  return closestAccepted(org, dir, tnear, tfar, 16, [part](int p) { return p == part; });
}

bool RayScene::occluded(const glm::vec3& org, const glm::vec3& dir, float tnear, float tfar, int skipEye) const {
  if (triangles_ == 0) return false;
  if (skipEye >= 0) return intersect(org, dir, tnear, tfar, skipEye).hit();
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRay r;
  setRay(r, org, dir, tnear, tfar);
  rtcOccluded1(impl_->scene, &ctx, &r);
  return r.tfar < 0.0f;  // Embree sets tfar to -inf on a hit
}

RayScene::Surface RayScene::surface(const RayHit& h, const glm::vec3& org, const glm::vec3& dir) const {
  Surface s;
  const PartGeometry& g = parts_[size_t(h.part)];
  const uint32_t i0 = g.indices[3 * size_t(h.prim)], i1 = g.indices[3 * size_t(h.prim) + 1],
                 i2 = g.indices[3 * size_t(h.prim) + 2];
  const float b1 = h.bary.x, b2 = h.bary.y, b0 = 1.0f - b1 - b2;
  s.position = org + dir * h.t;
  glm::vec3 ng = glm::cross(g.positions[i1] - g.positions[i0], g.positions[i2] - g.positions[i0]);
  const float l = glm::length(ng);
  s.geometricNormal = l > 0.0f ? ng / l : glm::vec3(0, 0, 1);
  const glm::vec3 n = b0 * g.normals[i0] + b1 * g.normals[i1] + b2 * g.normals[i2];
  const float ln = glm::length(n);
  s.normal = ln > 0.0f ? n / ln : s.geometricNormal;
  if (!g.uvs.empty()) s.uv = b0 * g.uvs[i0] + b1 * g.uvs[i1] + b2 * g.uvs[i2];
  return s;
}

}  // namespace eyetooth
