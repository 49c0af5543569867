#include "render/offline/environment_light.h"

#include <algorithm>
#include <cmath>

#include "render/core/environment.h"

namespace eyetooth {

namespace {
constexpr double kPi = 3.14159265358979323846;

// Index of the interval of `cdf` (size n+1, cdf[0] = 0, cdf[n] = 1) holding u.
int findInterval(const double* cdf, int n, double u) {
  const double* it = std::upper_bound(cdf, cdf + n + 1, u);
  return std::clamp(int(it - cdf) - 1, 0, n - 1);
}
}  // namespace

EnvironmentLight::EnvironmentLight(const Image& img, double rotationDeg, double scale)
    : w_(std::max(1, img.width)), h_(std::max(1, img.height)), rotation_(rotationDeg), scale_(scale) {
  radiance_.assign(size_t(w_) * h_, glm::dvec3(0.0));
  texelPdf_.assign(size_t(w_) * h_, 0.0);
  rowCdf_.assign(size_t(h_) + 1, 0.0);
  colCdf_.assign(size_t(h_) * (w_ + 1), 0.0);
  double total = 0.0, solidTotal = 0.0;
  std::vector<double> rowWeight(size_t(h_), 0.0);
  for (int y = 0; y < h_; ++y) {
    // Solid angle of a texel of row y: (2 pi / w) (cos theta0 - cos theta1).
    const double t0 = kPi * y / h_, t1 = kPi * (y + 1) / h_;
    const double solid = 2.0 * kPi / w_ * (std::cos(t0) - std::cos(t1));
    double* cdf = &colCdf_[size_t(y) * (w_ + 1)];
    for (int x = 0; x < w_; ++x) {
      glm::dvec3 L(0.0);
      if (img.width > 0 && !img.pixels.empty()) {
        const float* p = img.at(x, y);
        L = glm::max(glm::dvec3(p[0], p[1], p[2]), glm::dvec3(0.0)) * scale;
        if (!std::isfinite(L.x + L.y + L.z)) L = glm::dvec3(0.0);
      }
      radiance_[size_t(y) * w_ + x] = L;
      mean_ += L * solid;
      solidTotal += solid;
      // A floor keeps every direction samplable (MIS needs pdf > 0 wherever there is radiance).
      const double lum = 0.2126 * L.r + 0.7152 * L.g + 0.0722 * L.b + 1e-6;
      cdf[x + 1] = cdf[x] + lum * solid;
    }
    rowWeight[size_t(y)] = cdf[w_];
    total += cdf[w_];
  }
  mean_ /= std::max(solidTotal, 1e-12);
  for (int y = 0; y < h_; ++y) {
    double* cdf = &colCdf_[size_t(y) * (w_ + 1)];
    const double rw = rowWeight[size_t(y)];
    for (int x = 0; x < w_; ++x) texelPdf_[size_t(y) * w_ + x] = (cdf[x + 1] - cdf[x]) / total;
    for (int x = 1; x <= w_; ++x) cdf[x] = rw > 0.0 ? cdf[x] / rw : double(x) / w_;
    rowCdf_[size_t(y) + 1] = rowCdf_[size_t(y)] + rw / total;
  }
  rowCdf_[size_t(h_)] = 1.0;
}

int EnvironmentLight::texel(const glm::dvec3& dirEnv, int& x, int& y) const {
  const glm::dvec2 uv = equirectUv(dirEnv);
  x = std::clamp(int(uv.x * w_), 0, w_ - 1);
  y = std::clamp(int(uv.y * h_), 0, h_ - 1);
  return y * w_ + x;
}

glm::dvec3 EnvironmentLight::radiance(const glm::dvec3& dirWorld) const {
  // Bilinear between texel centres (wrapping in u), as the raster's filtered cube map shows it;
  // the sampling pdf stays piecewise constant (any pdf > 0 wherever there is radiance is unbiased).
  const glm::dvec2 uv = equirectUv(worldToEnvironment(dirWorld, rotation_));
  const double x = uv.x * w_ - 0.5, y = std::clamp(uv.y * h_ - 0.5, 0.0, double(h_ - 1));
  const int x0 = int(std::floor(x)), y0 = std::min(int(y), h_ - 1), y1 = std::min(y0 + 1, h_ - 1);
  const double fx = x - x0, fy = y - y0;
  auto at = [&](int xi, int yi) { return radiance_[size_t(yi) * w_ + size_t(((xi % w_) + w_) % w_)]; };
  return glm::mix(glm::mix(at(x0, y0), at(x0 + 1, y0), fx), glm::mix(at(x0, y1), at(x0 + 1, y1), fx), fy);
}

double EnvironmentLight::pdf(const glm::dvec3& dirWorld) const {
  int x, y;
  const int i = texel(worldToEnvironment(dirWorld, rotation_), x, y);
  const double t0 = kPi * y / h_, t1 = kPi * (y + 1) / h_;
  const double solid = 2.0 * kPi / w_ * (std::cos(t0) - std::cos(t1));
  return texelPdf_[size_t(i)] / std::max(solid, 1e-300);
}

glm::dvec3 EnvironmentLight::sample(double u1, double u2, glm::dvec3& dirWorld, double& pdfOut) const {
  const int y = findInterval(rowCdf_.data(), h_, u1);
  const double* cdf = &colCdf_[size_t(y) * (w_ + 1)];
  const int x = findInterval(cdf, w_, u2);
  // Uniform in solid angle within the texel: u uniform, cos(theta) uniform.
  const double ru = (u1 - rowCdf_[size_t(y)]) / std::max(rowCdf_[size_t(y) + 1] - rowCdf_[size_t(y)], 1e-300);
  const double rv = (u2 - cdf[x]) / std::max(cdf[x + 1] - cdf[x], 1e-300);
  const double c0 = std::cos(kPi * y / h_), c1 = std::cos(kPi * (y + 1) / h_);
  const double cosT = c0 + std::clamp(ru, 0.0, 1.0) * (c1 - c0);
  const double u = (x + std::clamp(rv, 0.0, 1.0)) / w_;
  const double v = std::acos(std::clamp(cosT, -1.0, 1.0)) / kPi;
  dirWorld = environmentToWorld(equirectDirection(u, v), rotation_);
  const double solid = 2.0 * kPi / w_ * (c0 - c1);
  pdfOut = texelPdf_[size_t(y) * w_ + x] / std::max(solid, 1e-300);
  return radiance(dirWorld);
}

}  // namespace eyetooth
