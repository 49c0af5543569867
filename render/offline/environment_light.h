// The look's environment as a light for the path tracer: radiance by direction (bilinear
// between the equirect's texel centres, as the raster's filtered cube map), and importance
// sampling proportional to texel luminance x solid angle (Pharr, Jakob & Humphreys, PBRT 3rd ed.,
// 14.2.4: a marginal CDF over rows, a conditional CDF over each row's texels).
// Directions are world-space; env.rotation and 2^env.intensity are applied here.
#pragma once
#include <glm/glm.hpp>
#include <vector>

#include "render/core/image.h"

namespace eyetooth {

class EnvironmentLight {
public:
  // `equirect`: linear RGBA, row 0 = +y (render/core/environment.h). rotationDeg: env.rotation;
  // scale: 2^env.intensity.
  EnvironmentLight(const Image& equirect, double rotationDeg, double scale);

  glm::dvec3 radiance(const glm::dvec3& dirWorld) const;
  // A direction with probability density pdf (per steradian) and its radiance; u in [0,1)^2.
  glm::dvec3 sample(double u1, double u2, glm::dvec3& dirWorld, double& pdf) const;
  double pdf(const glm::dvec3& dirWorld) const;
  // The radiance averaged over the sphere (a uniform environment of this radiance has the same power).
  glm::dvec3 mean() const { return mean_; }

private:
  int texel(const glm::dvec3& dirEnv, int& x, int& y) const;
  int w_ = 0, h_ = 0;
  double rotation_ = 0.0, scale_ = 1.0;
  std::vector<glm::dvec3> radiance_;    // w*h, scaled
  std::vector<double> rowCdf_;          // h+1: marginal over rows
  std::vector<double> colCdf_;          // h*(w+1): conditional within each row
  std::vector<double> texelPdf_;        // w*h: the discrete probability of each texel
  glm::dvec3 mean_{0.0};
};

}  // namespace eyetooth
