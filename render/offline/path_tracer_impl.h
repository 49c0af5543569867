// The path tracer's internals (render/offline/path_tracer.h), shared by its two halves:
// path_scene.cpp builds the Impl from a scene and a look (rays, lights, media, materials,
// textures), path_tracer.cpp traces with it (intersection, materials, lights, paths, AOVs).
// Not part of the interface: only those two files include it.
#pragma once
#include <atomic>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "render/core/camera.h"
#include "render/core/lash_strands.h"
#include "render/core/material_constants.h"
#include "render/core/params.h"
#include "render/offline/environment_light.h"
#include "render/offline/path_bsdf.h"
#include "render/offline/path_lights.h"
#include "render/offline/path_optics.h"
#include "render/offline/path_tracer.h"
#include "render/offline/ray_scene.h"
#include "render/offline/sampling.h"

namespace eyetooth {

using glm::dvec2;
using glm::dvec3;
using sampling::Rng;
using namespace pathtrace;

// ---- materials ---------------------------------------------------------------------------------

struct PartMaterial {
  Material base;
  std::optional<Image> albedoMap;  // linear (decoded from sRGB)
  bool skinRegions = false;
  // Teeth (1) and gums or tongue (2): teeth.frag's procedural colours (render/core/mouth_albedo.h).
  int mouth = 0;
  SceneDentition dentition;
  glm::mat4 worldToObject{1.0f};
  std::shared_ptr<const MeshData> mesh;  // for the loaded teeth's crown layout (layoutUvs)
};

// ---- the tracer ----------------------------------------------------------------------------------

struct PathTracer::Impl {
  Look look;
  PathSettings settings;
  int w = 0, h = 0;
  Camera camera;
  dvec3 camForward{0, 0, -1};
  double exposure = 1.0, eps = 1e-3;
  std::unique_ptr<RayScene> rays;
  // The lash cards: a hit counts only on a strand (render/core/lash_strands.h; RayScene's filter).
  struct LashCards {
    std::shared_ptr<const MeshData> mesh;
    std::vector<glm::vec4> coords;  // per vertex: strand coordinates
  };
  std::map<int, LashCards> lashCards;  // by part
  LashStrandParams lashParams;
  MaterialConstants skinConstants;  // materialConstants(look, "skin"), once
  std::unique_ptr<EnvironmentLight> env;
  bool envOn = false, backgroundEnv = false;
  dvec3 backgroundColor{0.0};
  std::vector<TracerLight> lights;
  std::vector<PartMaterial> parts;
  std::vector<SceneEye> eyes;
  std::vector<DiffusionProfile3> profiles;  // per medium in use
  int scleraProfile = -1;
  Image irisTex, scleraTex;
  dvec3 irisTint{1.0}, scleraTint{1.0};
  double limbalRing = 0.0, pupilMm = 4.0;
  dvec3 scleraAlbedoConst{0.75};
  std::vector<double> sum;            // w*h*4: RGB radiance sums, coverage
  std::vector<float> normal, depth, material;  // w*h*3, w*h, w*h
  std::vector<unsigned char> covered;  // centre ray hit
  int done = 0;
  mutable std::atomic<uint64_t> rayCount{0};  // flushed from each thread's tally once per row

  // ---- scene queries ----
  struct Hit {
    enum class Kind { None, Mesh, Sclera, Cornea, IrisPlane } kind = Kind::None;
    double t = kInf;
    dvec3 p{0.0}, n{0, 0, 1}, ng{0, 0, 1};
    dvec2 uv{0.0};
    int part = -1, eye = -1;
    int prim = -1;            // mesh: triangle and Embree's barycentrics (per-vertex data)
    glm::vec2 bary{0.0f};
    dvec3 local{0.0};  // eye-local point (analytic eyes)
  };

  Hit intersect(const dvec3& o, const dvec3& d, double tMax, bool insideEyeOf, int eyeIndex) const;
  bool occluded(const dvec3& o, const dvec3& d, double dist) const;
  Material materialAt(const Hit& hit) const;
  // Radiance along a ray; *materialOut (camera rays): 1 when it meets the scene (coverage).
  dvec3 shadeRay(dvec3 o, dvec3 d, Rng& rng, bool camera, int* materialOut) const;
  // The AOVs of the first surface along a camera ray (overlays passed through).
  void firstHitAovs(dvec3 o, const dvec3& d, int& material, dvec3& normal, double& depth) const;
  dvec3 directLight(const Material& m, const dvec3& p, const dvec3& n, const dvec3& ng, const dvec3& wo, bool diffuseOnly,
                    Rng& rng) const;
  dvec3 irisDirect(const Hit& hit, const Material& m, Rng& rng) const;
  dvec3 specDirect(const Material& m, const dvec3& p, const dvec3& n, const dvec3& ng, const dvec3& wo) const;
  // no: the exit's geometric normal (ray offsets), ns: its shading normal (interpolated).
  // channel >= 0: the radius from that channel's profile, weight in that channel only (the
  // others 0); -1: one of the three at random, MIS-weighted over all.
  bool subsurfaceExit(const Hit& hit, const Material& m, Rng& rng, int channel, dvec3& po, dvec3& no, dvec3& ns,
                      dvec3& weight) const;
  dvec3 background(const dvec3& d) const;
};

}  // namespace eyetooth
