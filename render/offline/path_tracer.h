// The path-traced reference (issue 13): the scene of the raster view — parts, camera, lights,
// environment — rendered by a unidirectional path tracer on the CPU (Embree 3), as ground truth
// for the real-time look. GL-free. docs/REFERENCE_RENDER.md has the method and the measured
// errors of the real-time look against it.
//
// Two models of the surfaces (PathSettings::brdf):
//  - physical: what the real-time approximations stand for, simulated. Lambertian diffuse with
//    subsurface scattering (Christensen & Burley 2015 profiles from the baker's tissue optics,
//    render/offline/media.h; the surface's own albedo, as Cycles and Arnold do) in skin, sclera,
//    teeth, gums and tongue; the spec's normalized Blinn-Phong lobes (1.3.1) as true BRDFs with
//    the Fresnel term on h.v; the cornea a refracting dielectric (IOR cornea.ior) over the iris
//    plane; the tear film a smooth thin dielectric coat. No soft terminator, hybrid normals,
//    scatter blends, SSAO, iris darkening or caustic normal: the transport they approximate is
//    traced instead. Lights are spheres and cones of their angular size (lightN.softness).
//  - spec: exactly the real-time BRDFs (Lambert or the soft terminator per shading.diffuse_model,
//    normalized Blinn-Phong with the spec's Fresnel on n.v, the environment through the same
//    lobes), delta lights, but full visibility: the oracle that the tracer itself agrees with the
//    raster renderer (tests/gl/test_path_tracer.cpp, the reference sphere).
//
// Units (docs/REFERENCE_RENDER.md, "Light units"): eyetooth's light intensity is defined by the
// raster's D = alpha E (n.l): a white Lambertian facing a light of intensity E shows radiance E.
// The tracer therefore gives a light of intensity E the physical irradiance pi E (point lights
// the radiant intensity pi I), so that diffuse shading agrees and the environment, already in
// radiance, needs no factor.
//
// Deterministic for a seed: sample s of pixel (x, y) draws from a generator fixed by
// (seed, x, y, s), whatever the thread count or the number of addSamples calls.
#pragma once
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>

#include "render/core/environment.h"
#include "render/core/image.h"
#include "render/core/scene_parts.h"

namespace eyetooth {

class Look;

struct PathSettings {
  enum class Brdf { Physical, Spec };
  Brdf brdf = Brdf::Physical;
  uint32_t seed = 1;
  int maxBounces = 8;          // surface interactions after the camera ray (Russian roulette from 3)
  int threads = 0;             // 0: every core
  // The pupil the iris shows, mm; <= 0: the look's (pupil.diameter in manual mode, else the
  // steady state of Watson & Yellott for the light reaching the eyes, as the raster's still).
  double pupilDiameterMm = 0.0;
  int threadCount() const;
};

// One pass of progress: samples done of the pass's total over all pixels.
using PathProgressFn = std::function<void(double fraction)>;

class PathTracer {
public:
  // Builds the ray-tracing scene of `scene` for `look` (both are copied: the tracer keeps no
  // reference to them, so another thread may own it). `environment`:
  // the map to light with (null: loadLookEnvironment(look) when env.enabled). Throws
  // std::runtime_error with a one-line reason (Embree, an unreadable environment).
  PathTracer(const SceneParts& scene, const Look& look, int width, int height, const PathSettings& settings,
             const EnvironmentMap* environment = nullptr);
  ~PathTracer();
  PathTracer(const PathTracer&) = delete;
  PathTracer& operator=(const PathTracer&) = delete;

  // Adds `count` samples to every pixel (samples samplesDone() .. + count - 1). Returns false when
  // *cancel was raised: the image then keeps only the samples of the calls that completed.
  bool addSamples(int count, const PathProgressFn& progress = {}, const std::atomic<bool>* cancel = nullptr);
  int samplesDone() const;
  int width() const;
  int height() const;

  // The mean so far: linear radiance x 2^post.exposure, RGBA, alpha = the fraction of the pixel
  // covered by the scene (as the raster's readLinear). Black before the first sample.
  Image beauty() const;
  // The AOVs of the pixel centres' first hits, laid out as Renderer::readAov's (4 channels,
  // alpha = coverage): world shading normal, depth along the view axis (scene units, 0 on the
  // background), ET_MATERIAL_* id (iris where the cornea shows the iris, as eye.frag).
  Image normalAov() const;
  Image depthAov() const;
  Image materialAov() const;

  uint64_t rays() const;        // rays traced so far
  double pupilDiameterMm() const;

  struct Impl;

private:
  std::unique_ptr<Impl> impl_;
};

// The display image of a linear beauty (already exposed): post.tonemap (ACES filmic fit or none)
// and sRGB encoding, the CPU twin of shaders/post_tonemap.frag. Alpha 1 (as Renderer::readDisplay).
Image displayFromLinear(const Image& exposedLinear, const Look& look);

// The radiance adapting the pupils, as Renderer::adaptingRadiance computes it on the GPU: the
// lights' illuminance at the corneal apices over pi towards the face front, plus the
// environment's E_d there (computed from the map).
double adaptingRadianceCpu(const SceneParts& scene, const Look& look, const Image* environmentEquirect);

}  // namespace eyetooth
