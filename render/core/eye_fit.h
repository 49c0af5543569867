// Fitting an eye to loaded eyeball meshes: the sclera sphere, the optical axis, the
// limbus, the corneal apex and the iris plane, in the eye-local frame of
// render/core/eye_model.h (origin at the sphere's centre, +z the optical axis).
//
// 1. Sphere: area-weighted least squares through the sclera part's vertices, trimmed
//    (the vertices nearest the sphere that hold 75 % of the area, refitted until the set
//    is stable, then every vertex within max(0.1 % r, 3 rms) of it), so neither a
//    corneal bulge nor a dense cornea tessellation pulls it. Cornea parts never enter it.
// 2. Cornea: the largest connected patch of the cornea surface (the cornea parts when
//    there are any, else the sclera part's own bulge) lying beyond the sphere by more
//    than that tolerance. Its rim, the limbus ring (the vertices just outside the patch,
//    or its open edge), gives the optical axis as the normal of the ring's plane (PCA),
//    the ring radius and z; the apex is the patch's farthest point along the axis.
// 3. Iris: the iris parts' vertices in front of the centre; the iris plane is their
//    median z near the axis, its normal the axis where there is a disc (preferred to the
//    rim), and the disc's edge (where the part leaves that plane) is the
//    limbus radius when it lies inside the cornea's rim (ICT-FaceKit: the bulge blends
//    into the sphere well outside the iris).
#pragma once
#include <glm/glm.hpp>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "render/core/eye_model.h"
#include "render/core/mesh_data.h"

namespace eyetooth {

struct EyeFit {
  glm::dvec3 centre{0.0};
  double radius = 0.0;              // same units as the points (mm in scenes)
  glm::dvec3 axis{0.0, 0.0, 1.0};   // unit optical axis, out of the front
  size_t inliers = 0;               // sclera vertices on the sphere
  double rms = 0.0;                 // rms distance of the inliers from the sphere
  // Eye-local (z along the axis from the centre), NaN where the mesh does not say:
  double limbusRadius = NAN;        // where the iris meets the sclera under the cornea
  double limbusZ = NAN;             // z of the limbus circle
  double apexZ = NAN;               // z of the corneal apex
  double irisZ = NAN;               // z of the iris plane
  double ringRadius = NAN;          // the cornea's rim (where the bulge meets the sphere)
  std::string axisFrom;             // "iris disc", "limbus ring (...)", "iris centroid", "fallback"
  std::string limbusFrom;           // "limbus ring", "iris disc", ""
  bool hasCornea() const { return std::isfinite(apexZ); }
};

struct EyeFitInput {
  const MeshData* sclera = nullptr;           // the eyeball (positions + triangles)
  std::vector<const MeshData*> corneas;       // separate cornea shells (vertices far from this eye are ignored)
  std::vector<const MeshData*> irises;        // iris / pupil parts (likewise)
  glm::dvec3 fallbackAxis{0.0, 0.0, 1.0};     // when neither a cornea nor an iris says where the front is
};

// nullopt with fewer than 10 sclera vertices or a degenerate configuration.
std::optional<EyeFit> fitEye(const EyeFitInput& in);

// The eye model on a fit: the fitted sphere radius, limbus (radius and plane) and iris plane,
// and the corneal apex radius R that puts the Nishino & Nayar cap (eccentricity from
// `parameters`) through the fitted apex and limbus: p h^2 - 2 R h + r_L^2 = 0, h the cap
// height. What the mesh does not say comes from `parameters` (the look's eye.*).
EyeGeometry eyeGeometryFromFit(const EyeFit& fit, const EyeGeometry& parameters);

}  // namespace eyetooth
