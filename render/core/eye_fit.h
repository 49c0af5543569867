// Fitting an eye to a loaded eyeball mesh: a sphere through the sclera's vertices,
// robust to the corneal bulge (points well outside the first fit are dropped and the
// sphere refitted), and the optical axis from the centre towards the iris (or the bulge).
#pragma once
#include <glm/glm.hpp>
#include <optional>
#include <vector>

namespace eyetooth {

struct EyeFit {
  glm::dvec3 centre{0.0};
  double radius = 0.0;              // same units as the points (mm in scenes)
  glm::dvec3 axis{0.0, 0.0, 1.0};   // unit optical axis, out of the front
  size_t inliers = 0;               // points on the sphere (the bulge and outliers excluded)
};

// Least-squares sphere (algebraic fit, then refits trimming the points farthest from it
// until all left lie within 0.4 % of r). The axis points at the centroid of
// the excluded corneal bulge; without a bulge at `irisCentre` (the eye's iris part, when it
// lies well in front of the centre), else along `fallbackAxis`. nullopt with fewer than 10
// points or a degenerate configuration.
std::optional<EyeFit> fitEye(const std::vector<glm::dvec3>& scleraPoints, const glm::dvec3* irisCentre,
                             const glm::dvec3& fallbackAxis);

}  // namespace eyetooth
