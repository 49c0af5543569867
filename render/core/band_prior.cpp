#include "render/core/band_prior.h"

#include <algorithm>
#include <cmath>

#include <glm/vec4.hpp>

namespace eyetooth {

std::vector<double> bandPriorRowCosts(const std::vector<BandPriorPart>& parts, const glm::mat4& viewProj, int width,
                                      int height) {
  if (width < 1 || height < 1) return {};
  std::vector<double> rows(size_t(height), 0.0);
  for (const BandPriorPart& p : parts) {
    if (!(p.lo.x <= p.hi.x && p.lo.y <= p.hi.y && p.lo.z <= p.hi.z) || !(p.weight > 0.0f)) continue;
    const glm::mat4 m = viewProj * p.model;
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    int behind = 0;
    for (int c = 0; c < 8; ++c) {
      const glm::vec4 q = m * glm::vec4(c & 1 ? p.hi.x : p.lo.x, c & 2 ? p.hi.y : p.lo.y, c & 4 ? p.hi.z : p.lo.z, 1.0f);
      if (!(q.w > 0.0f) || !std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.w)) {
        ++behind;
        continue;
      }
      // NDC -1..1 to pixels; GL rows bottom up.
      const double x = (double(q.x) / q.w * 0.5 + 0.5) * width, y = (double(q.y) / q.w * 0.5 + 0.5) * height;
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
      y0 = std::min(y0, y);
      y1 = std::max(y1, y);
    }
    if (behind == 8) continue;  // wholly behind the camera: not seen
    if (behind > 0) {           // around the camera: it may cover anything
      x0 = y0 = 0.0;
      x1 = width;
      y1 = height;
    }
    x0 = std::max(x0, 0.0);
    x1 = std::min(x1, double(width));
    y0 = std::max(y0, 0.0);
    y1 = std::min(y1, double(height));
    if (!(x1 > x0) || !(y1 > y0)) continue;  // off screen
    const double perRow = double(p.weight) * (x1 - x0);
    const int r0 = int(std::floor(y0)), r1 = std::min(int(std::ceil(y1)), height);
    for (int r = r0; r < r1; ++r) {
      // The row's covered fraction (the box's first and last rows partly).
      const double cover = std::min(y1, double(r + 1)) - std::max(y0, double(r));
      rows[size_t(r)] += perRow * std::max(cover, 0.0);
    }
  }
  return rows;
}

}  // namespace eyetooth
