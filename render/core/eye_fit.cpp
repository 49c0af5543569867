#include "render/core/eye_fit.h"

#include <algorithm>
#include <cmath>

namespace eyetooth {

namespace {

// Sphere through points (algebraic: |p|^2 = 2 c.p + d, d = r^2 - |c|^2), over the points with keep[i].
bool fitSphere(const std::vector<glm::dvec3>& pts, const std::vector<char>& keep, glm::dvec3& c, double& r) {
  double a[4][5] = {};
  size_t n = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    if (!keep[i]) continue;
    const glm::dvec3& p = pts[i];
    const double row[4] = {2 * p.x, 2 * p.y, 2 * p.z, 1.0};
    const double rhs = glm::dot(p, p);
    for (int j = 0; j < 4; ++j) {
      for (int k = 0; k < 4; ++k) a[j][k] += row[j] * row[k];
      a[j][4] += row[j] * rhs;
    }
    ++n;
  }
  if (n < 10) return false;
  for (int col = 0; col < 4; ++col) {  // Gaussian elimination with partial pivoting
    int piv = col;
    for (int j = col + 1; j < 4; ++j)
      if (std::abs(a[j][col]) > std::abs(a[piv][col])) piv = j;
    if (std::abs(a[piv][col]) < 1e-12) return false;
    for (int k = 0; k < 5; ++k) std::swap(a[col][k], a[piv][k]);
    for (int j = 0; j < 4; ++j) {
      if (j == col) continue;
      const double f = a[j][col] / a[col][col];
      for (int k = col; k < 5; ++k) a[j][k] -= f * a[col][k];
    }
  }
  c = glm::dvec3(a[0][4] / a[0][0], a[1][4] / a[1][1], a[2][4] / a[2][2]);
  const double d = a[3][4] / a[3][3];
  const double r2 = d + glm::dot(c, c);
  if (!(r2 > 0.0)) return false;
  r = std::sqrt(r2);
  return true;
}

}  // namespace

std::optional<EyeFit> fitEye(const std::vector<glm::dvec3>& pts, const glm::dvec3* irisCentre,
                             const glm::dvec3& fallbackAxis) {
  std::vector<char> keep(pts.size(), 1);
  EyeFit f;
  if (!fitSphere(pts, keep, f.centre, f.radius)) return std::nullopt;
  // Trim: the corneal bulge pulls the first sphere forward and larger, so drop the points
  // farthest from the current sphere (at most a tenth of those left per round) until every
  // point left lies within 0.4 % of r of it, and refit.
  for (int iter = 0; iter < 40; ++iter) {
    std::vector<double> res;
    for (size_t i = 0; i < pts.size(); ++i)
      if (keep[i]) res.push_back(std::abs(glm::length(pts[i] - f.centre) - f.radius));
    std::vector<double> sorted = res;
    std::sort(sorted.begin(), sorted.end());
    const double tol = 0.004 * f.radius;
    if (sorted.back() <= tol) break;
    const double cut = std::max(tol, sorted[size_t(0.9 * double(sorted.size() - 1))]);
    std::vector<char> next = keep;
    for (size_t i = 0; i < pts.size(); ++i)
      if (keep[i] && std::abs(glm::length(pts[i] - f.centre) - f.radius) > cut) next[i] = 0;
    glm::dvec3 c;
    double r;
    if (!fitSphere(pts, next, c, r)) break;
    keep = next;
    f.centre = c;
    f.radius = r;
  }
  f.inliers = size_t(std::count(keep.begin(), keep.end(), 1));
  // The axis: towards the corneal bulge (the points left out, beyond the sphere) when there is
  // one; else towards the iris part's centroid when it sits well in front of the centre (an iris
  // disc; ICT's iris part is a whole inner shell whose centroid is the centre itself); else the fallback.
  glm::dvec3 axis = fallbackAxis;
  glm::dvec3 bulge(0.0);
  size_t nb = 0;
  for (size_t i = 0; i < pts.size(); ++i)
    if (!keep[i] && glm::length(pts[i] - f.centre) > f.radius) bulge += pts[i], ++nb;
  if (nb >= 3 && nb * 50 >= pts.size()) axis = bulge / double(nb) - f.centre;
  else if (irisCentre && glm::length(*irisCentre - f.centre) > 0.3 * f.radius) axis = *irisCentre - f.centre;
  if (glm::length(axis) < 1e-12) axis = glm::dvec3(0, 0, 1);
  f.axis = glm::normalize(axis);
  return f;
}

}  // namespace eyetooth
