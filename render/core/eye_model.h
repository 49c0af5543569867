// The generic eye: geometry in millimetres in the eye-local frame (origin at
// the eyeball centre, +z the optical axis out of the front, +y up), and the
// corneal ray trace that the shader (shaders/common_eye.glsl) mirrors.
//
// Sclera: a sphere (ANATOMY.md: radius ≈ 12 mm). Cornea: the Nishino & Nayar
// 2004 ellipsoid cap (spec ref [3]); in apex coordinates z_a (depth into the
// eye from the apex), p z_a² − 2 R z_a + ρ² = 0 with p = 1 − e², apex radius of
// curvature R = 7.8 mm, eccentricity e = 0.5, cut at the limbus radius r_L = 5.5 mm.
// Iris: a plane disc at a depth behind the apex (anterior chamber ≈ 3 mm).
#pragma once
#include <glm/glm.hpp>
#include <cmath>
#include <optional>

#include "render/core/mesh_data.h"

namespace eyetooth {

class Look;

struct EyeGeometry {
  double scleraRadius = 12.0;      // mm
  double corneaApexRadius = 7.8;   // mm, R
  double corneaEccentricity = 0.5; // e
  double limbusRadius = 5.5;       // mm, r_L (also the visible iris radius)
  double irisDepth = 3.0;          // mm from the corneal apex to the iris plane
  // Fitted eyes (render/core/eye_fit.h) say where their limbus and iris are; NaN: the
  // generated eye's rule (limbus on the sphere, iris irisDepth behind the apex).
  double limbusZFixed = NAN;       // z of the limbus plane
  double irisZFixed = NAN;         // z of the iris plane

  static EyeGeometry fromLook(const Look& look);

  double p() const { return 1.0 - corneaEccentricity * corneaEccentricity; }
  // z of the limbus circle (where the cornea meets the sclera sphere, or limbusZFixed).
  double limbusZ() const;
  // Cornea cap height from the limbus plane to the apex (≈ 2.16 mm by default).
  double capHeight() const;
  double apexZ() const { return limbusZ() + capHeight(); }
  // The iris plane z; never in front of the limbus plane.
  double irisZ() const;
  // Corneal depth below the apex at radius ρ (apex coordinates), ρ ≤ r_L.
  double corneaDepthAt(double rho) const;
  // Outward unit normal of the corneal ellipsoid at eye-local point q on it.
  glm::dvec3 corneaNormal(const glm::dvec3& q) const;
};

struct CorneaHit {
  glm::dvec3 point;    // on the cornea, eye-local mm
  glm::dvec3 normal;   // outward
};

// First intersection of the ray (eye-local) with the corneal cap, if any.
std::optional<CorneaHit> intersectCornea(const EyeGeometry& g, const glm::dvec3& origin, const glm::dvec3& dir);
// The ray parameter of the nearest cap intersection beyond tMin (from outside or inside the eye).
std::optional<double> corneaRayT(const EyeGeometry& g, const glm::dvec3& origin, const glm::dvec3& dir, double tMin);

// Snell refraction of unit `dir` at unit normal `n` (facing against dir),
// eta = n_outside / n_inside. nullopt on total internal reflection.
std::optional<glm::dvec3> refractRay(const glm::dvec3& dir, const glm::dvec3& n, double eta);

struct IrisHit {
  glm::dvec3 corneaPoint;  // where the view ray entered the cornea
  glm::dvec3 irisPoint;    // where the refracted ray meets the iris plane (may be outside the iris disc)
};

// Traces a view ray (eye-local) through the cornea (air -> aqueous, `ior`)
// to the iris plane. nullopt when the ray misses the cornea or does not reach the plane.
std::optional<IrisHit> traceToIris(const EyeGeometry& g, double ior, const glm::dvec3& origin, const glm::dvec3& dir);

// The concave normal of the iris caustics approximation (spec 1.5): the corneal
// normal above iris point (x, y), inverted in x and y, its z scaled by zScale.
glm::dvec3 concaveIrisNormal(const EyeGeometry& g, double x, double y, double zScale);

// The eyeball surface: sclera sphere from the back pole to the limbus, then the
// corneal cap to the apex, as a surface of revolution about +z, with analytic normals.
MeshData makeEyeballMesh(const EyeGeometry& g, int segments = 128, int scleraRings = 64, int corneaRings = 32);

}  // namespace eyetooth
