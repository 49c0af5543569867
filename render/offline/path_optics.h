// The optics of the path tracer's analytic eye and tissues (render/offline/path_tracer.h):
// ray intersections with the eyeball of render/core/eye_model.h (sclera sphere, corneal cap),
// the dielectric Fresnel equations, the refracted light path to a point of the iris (a caustic,
// found by Newton's method), and diffusion profiles per colour channel. GL- and Embree-free.
#pragma once
#include <glm/glm.hpp>
#include <optional>

#include "render/core/eye_model.h"
#include "render/core/shading_models.h"
#include "render/offline/media.h"

namespace eyetooth {

class Look;

// Unpolarized Fresnel reflectance of a smooth dielectric interface (Born & Wolf; PBRT eq. 8.2):
// cosI the cosine of incidence on the incoming side, eta = n_incoming / n_transmitted.
// 1 under total internal reflection.
double dielectricFresnel(double cosI, double eta);

// (Where a ray meets the corneal cap alone: corneaRayT in render/core/eye_model.h.)

// The eyeball from outside: the sclera sphere behind the limbus plane, the corneal cap in front.
struct EyeHit {
  bool hit = false;
  bool cornea = false;
  double t = 0.0;
  glm::dvec3 normal{0.0, 0.0, 1.0};  // outward, eye-local
};
EyeHit eyeballIntersect(const EyeGeometry& g, const glm::dvec3& o, const glm::dvec3& d, double tMin);

// The path by which light from direction l (eye-local, unit, towards the light) reaches the point
// x of the iris plane (eye-local, z = irisZ) through the cornea: the cornea point where it
// enters, the Fresnel transmission there (cornea IOR `ior` over air), and the irradiance gain
// E_iris / E_perpendicular = 1 / |det J| of the map from the beam's cross-section to the iris
// plane (J by central differences). found = false when no such path exists (the light reaches
// that point only through the opaque sclera, or Newton's method does not converge).
struct CausticPath {
  bool found = false;
  glm::dvec3 corneaPoint{0.0};
  double transmission = 0.0;
  double irradianceGain = 0.0;
};
CausticPath refractedLightPath(const EyeGeometry& g, double ior, const glm::dvec3& x, const glm::dvec3& l);

// Where a beam entering along -l through the point (a, b) of the plane perpendicular to l
// (through `x` offset along l) meets the iris plane; false when it misses the cap or the plane.
bool refractedBeamHit(const EyeGeometry& g, double ior, const glm::dvec3& x, const glm::dvec3& l, double a, double b,
                      glm::dvec2& hitXY, glm::dvec3* corneaPoint = nullptr, double* transmission = nullptr);

// Christensen & Burley profiles for the three channels of a medium (the baker's, scaled by
// bake.scattering), with tabulated inverse CDFs for fast radius sampling.
struct DiffusionProfile3 {
  DiffusionProfile channel[3];
  double maxRadius = 0.0;      // the largest channel's 99.9% radius, mm
  static constexpr int kTable = 256;
  double radiusTable[3][kTable + 1] = {};
  static DiffusionProfile3 fromMedium(const Medium& m, double scale);
  double sampleRadius(int c, double u) const;  // u in [0, 1): radius with density R_c(r) 2 pi r
};

// The diffuse albedo of a part's tissue in the path tracer: the baker's per model.
glm::vec3 bakeAlbedoForPath(ShadingModel model, const Look& look);

}  // namespace eyetooth
