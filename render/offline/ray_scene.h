// The scene's triangles for the offline renderers (the Virtual Light Stage baker, and the
// path-traced reference of issue 13): world-space geometry of every opaque, visible part in
// one Embree 3 BVH, one Embree geometry per part (geomID = index into SceneParts::parts).
// GL-free; thread-safe for queries once built. Units: the scene's (millimetres for heads).
#pragma once
#include <glm/glm.hpp>
#include <functional>
#include <memory>
#include <vector>

#include "render/core/scene_parts.h"

struct RTCFilterFunctionNArguments;  // Embree 3 (rtcore_common.h)

namespace eyetooth {

struct RayHit {
  int part = -1;          // index into SceneParts::parts; -1: the ray escaped
  int prim = -1;          // triangle of the part's mesh
  float t = 0.0f;         // distance along the (unit) ray direction
  glm::vec2 bary{0.0f};   // Embree's (u, v): the weights of the triangle's 2nd and 3rd vertex
  bool hit() const { return part >= 0; }
};

// Which parts a ray test sees. Overlays (eye occlusion, tear film), hidden parts, the
// cornea (transparent) and the lash cards (mostly gaps) never occlude in this model;
// a query can further skip one eye's parts (the iris bake traces out of its own eye).
class RayScene {
public:
  // Takes the world geometry of `scene`'s parts (transform applied) that
  // occludesInOfflineRender() accepts.
  explicit RayScene(const SceneParts& scene);
  // Takes the parts `include` accepts (the path tracer: its own choice of parts, the eyeballs
  // being analytic there). Hits on the parts `filtered` accepts count only where
  // `accept(part, prim, bary)` returns true (alpha-tested cards: the lashes' strands); the filter
  // runs inside Embree's traversal, for closest hits and occlusion alike, on any thread.
  using HitFilter = std::function<bool(int part, int prim, const glm::vec2& bary)>;
  RayScene(const SceneParts& scene, const std::function<bool(const ScenePart&)>& include,
           const std::function<bool(const ScenePart&)>& filtered = {}, HitFilter accept = {});
  ~RayScene();
  RayScene(const RayScene&) = delete;
  RayScene& operator=(const RayScene&) = delete;

  // Closest hit along org + t dir, t in (tnear, tfar). `skipEye` >= 0 passes through the parts of
  // that eye (SceneParts::eyes index).
  RayHit intersect(const glm::vec3& org, const glm::vec3& dir, float tnear, float tfar, int skipEye = -1) const;
  // Closest hit on part `part` only (subsurface probes), t in (tnear, tfar).
  RayHit intersectPart(const glm::vec3& org, const glm::vec3& dir, float tnear, float tfar, int part) const;
  // True when anything blocks the segment (tnear, tfar).
  bool occluded(const glm::vec3& org, const glm::vec3& dir, float tnear, float tfar, int skipEye = -1) const;

  // World-space attributes of a hit point (interpolated vertex normal, geometric normal, uv).
  struct Surface {
    glm::vec3 position{0.0f}, normal{0.0f, 0.0f, 1.0f}, geometricNormal{0.0f, 0.0f, 1.0f};
    glm::vec2 uv{0.0f};
  };
  Surface surface(const RayHit& h, const glm::vec3& org, const glm::vec3& dir) const;

  bool includes(int part) const { return part >= 0 && part < int(parts_.size()) && parts_[size_t(part)].included; }
  size_t triangleCount() const { return triangles_; }
  // World-space diagonal of everything included (sets ray offsets).
  float extent() const { return extent_; }

private:
  struct PartGeometry {
    bool included = false;
    int eye = -1;
    std::vector<glm::vec3> positions, normals;  // world
    std::vector<glm::vec2> uvs;
    std::vector<uint32_t> indices;
  };
  std::vector<PartGeometry> parts_;
  HitFilter accept_;
  struct FilterContext {
    const RayScene* scene;
    int part;
  };
  std::vector<FilterContext> filterContexts_;  // one per part (stable addresses: sized once)
  size_t triangles_ = 0;
  float extent_ = 1.0f;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  static void filterHit(const ::RTCFilterFunctionNArguments* args);
  // The closest hit whose part `accept` takes, restarting past the others (at most maxPasses).
  RayHit closestAccepted(const glm::vec3& org, const glm::vec3& dir, float tnear, float tfar, int maxPasses,
                         const std::function<bool(int part)>& accept) const;
};

// The default part filter: visible, drawn opaque, not cornea, not eyelashes.
bool occludesInOfflineRender(const ScenePart& part);

}  // namespace eyetooth
