// The generated dentition (spec 1.6; sizes from ANATOMY.md, Wheeler's tables):
// upper and lower arches of 14 teeth each (central incisor to second molar),
// distinct crown shapes per tooth type, placed along a parametric dental arch,
// with gums, in millimetres. Frame: x to the subject's left... image right,
// y up, z forward (out of the mouth); the occlusal plane is y = 0 at the midline.
#pragma once
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "render/core/mesh_data.h"

namespace eyetooth {

class Look;

enum class ToothType { CentralIncisor, LateralIncisor, Canine, FirstPremolar, SecondPremolar, FirstMolar, SecondMolar };

struct DentitionParams {
  float archWidth = 52.0f;     // mm, upper inter-molar width (the lower arch is 0.93×)
  float archDepth = 28.0f;     // mm, incisors to the line of the first molars
  float archShape = 2.2f;      // exponent of z = depth·(1 − |x/halfWidth|^shape): 2 parabolic, larger U-shaped
  float curveOfSpee = 1.5f;    // mm the occlusal plane rises towards the molars
  float overjet = 2.5f;        // mm the upper incisors sit in front of the lower
  float overbite = 2.5f;       // mm the upper incisors overlap the lower vertically
  float variation = 1.0f;      // 0..2 scale of the per-tooth random rotation/size
  float wear = 0.2f;           // 0..1 flattening of incisal edges and cusps
  uint32_t seed = 3;
};
DentitionParams dentitionFromLook(const Look& look);

struct Cylinder {
  glm::dvec3 point;    // a point on the axis
  glm::dvec3 axis;     // unit direction
  double radius = 0;
  // Outward unit normal of the cylinder at p (p's offset from the axis, normalized).
  glm::dvec3 normalAt(const glm::dvec3& p) const;
};

struct Dentition {
  MeshData teeth;       // all crowns, both arches
  MeshData gums;        // both gum strips
  // Least-squares fits to the labial/buccal crown surfaces (spec 1.2.4), one per arch:
  // [0] upper, [1] lower. Vertices carry their arch in uv.x (< 0.5 upper, >= 0.5 lower).
  Cylinder cylinders[2];
};

Dentition makeDentition(const DentitionParams& p);

// Least-squares cylinder through points: the axis direction is refined from
// `axisGuess` (Gauss-Newton on the two tilt angles) and, for each direction,
// the circle in the perpendicular plane is fitted algebraically (Kåsa) and
// then geometrically. Needs ≥ 6 points not on a line.
Cylinder fitCylinder(const std::vector<glm::dvec3>& points, const glm::dvec3& axisGuess);

}  // namespace eyetooth
