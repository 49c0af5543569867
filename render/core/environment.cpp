#include "render/core/environment.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "render/core/atomic_file.h"
#include "render/core/params.h"
#include "render/core/shading.h"

namespace fs = std::filesystem;

namespace eyetooth {

using shading::kPi;

glm::dvec3 equirectDirection(double u, double v) {
  const double phi = (u - 0.5) * 2.0 * kPi, theta = v * kPi;
  return {std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi)};
}

glm::dvec2 equirectUv(const glm::dvec3& d) {
  const glm::dvec3 n = glm::normalize(d);
  return {0.5 + std::atan2(n.x, -n.z) / (2.0 * kPi), std::acos(glm::clamp(n.y, -1.0, 1.0)) / kPi};
}

glm::dvec3 worldToEnvironment(const glm::dvec3& d, double rotationDeg) {
  const double a = -rotationDeg * kPi / 180.0, c = std::cos(a), s = std::sin(a);
  return {c * d.x + s * d.z, d.y, -s * d.x + c * d.z};
}

glm::dvec3 environmentToWorld(const glm::dvec3& d, double rotationDeg) {
  return worldToEnvironment(d, -rotationDeg);
}

DominantLight dominantLight(const EnvironmentMap& map) {
  // On a coarse copy (at most 128 x 64, box-filtered), each texel's luminance times its solid
  // angle: the flux from its direction.
  const Image& img = map.equirect;
  const int w = std::max(1, std::min(128, img.width)), h = std::max(1, std::min(64, img.height));
  std::vector<double> flux(size_t(w) * h, 0.0);
  std::vector<glm::dvec3> dir(size_t(w) * h);
  for (int y = 0; y < img.height; ++y) {
    // Solid angle of a texel of row y: (2 pi / W) (pi / H) sin(theta), theta from +y.
    const double dOmega = std::sin(kPi * (y + 0.5) / img.height) * (2.0 * kPi / img.width) * (kPi / img.height);
    for (int x = 0; x < img.width; ++x) {
      const float* px = img.at(x, y);
      flux[size_t(y * h / img.height) * w + size_t(x * w / img.width)] +=
          (0.2126 * px[0] + 0.7152 * px[1] + 0.0722 * px[2]) * dOmega;  // Rec.709 Y
    }
  }
  double total = 0.0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      dir[size_t(y) * w + x] = equirectDirection((x + 0.5) / w, (y + 0.5) / h);
      total += flux[size_t(y) * w + x];
    }
  DominantLight d;
  if (!(total > 0.0)) return d;
  // The brightest direction seen through a lobe of about 15 deg (cos^32): a key light or the sun,
  // not the mean of lights on opposite sides (which cancel). Then the flux-weighted mean
  // direction within 25 deg of it, and the share of all flux that arrives from there.
  double best = -1.0;
  glm::dvec3 peak(0, 1, 0);
  for (int cy = 0; cy < 32; ++cy)
    for (int cx = 0; cx < 64; ++cx) {
      const glm::dvec3 c = equirectDirection((cx + 0.5) / 64.0, (cy + 0.5) / 32.0);
      double sum = 0.0;
      for (size_t i = 0; i < flux.size(); ++i) {
        const double cosA = glm::dot(c, dir[i]);
        if (cosA > 0.8) sum += flux[i] * std::pow(cosA, 32.0);
      }
      if (sum > best) best = sum, peak = c;
    }
  const double cosCone = std::cos(25.0 * kPi / 180.0);
  glm::dvec3 mean(0.0);
  double inCone = 0.0;
  for (size_t i = 0; i < flux.size(); ++i)
    if (glm::dot(peak, dir[i]) > cosCone) mean += flux[i] * dir[i], inCone += flux[i];
  d.direction = glm::length(mean) > 0.0 ? glm::normalize(mean) : peak;
  d.directionality = inCone / total;
  return d;
}

const std::vector<std::string>& environmentExtensions() {
  static const std::vector<std::string> exts = {".exr", ".hdr"};
  return exts;
}

std::string environmentPathError(const std::string& path) {
  const ImageFileKind kind = imageFileKindFor(path);
  if (path.empty() || kind == ImageFileKind::Exr || kind == ImageFileKind::Hdr) return "";
  return "environment maps must be .exr or .hdr";
}

EnvironmentMap loadEnvironmentMap(const std::string& path) {
  if (auto e = environmentPathError(path); !e.empty() || path.empty())
    throw std::runtime_error("'" + path + "': " + (path.empty() ? std::string("no file given") : e));
  // Only the two HDR formats are read, each through its own reader (never OIIO's fallback
  // through every format), only for regular files (a FIFO or /dev/zero named .exr would block
  // or never end), and the size is checked from the header before any pixel is read.
  if (auto e = regularFileError(path); !e.empty())
    throw std::runtime_error("'" + path + "': " + e + (e == "is a directory" ? ", not an environment map" : ""));
  EnvironmentMap env;
  env.source = path;
  env.equirect = readImage(path, kMaxEnvWidth, kMaxEnvHeight);
  for (float& x : env.equirect.pixels) {
    if (!std::isfinite(x)) {
      ++env.nonFiniteTexels;
      x = 0.0f;
    } else if (x < 0.0f) {
      ++env.negativeValues;
      x = 0.0f;
    }
  }
  for (size_t p = 0; p < env.equirect.pixels.size(); p += 4) env.equirect.pixels[p + 3] = 1.0f;
  return env;
}

namespace {

struct SoftBox {
  glm::dvec3 axis;     // towards the light's centre
  double halfW, halfH; // half extents in tangent units (tan of the half angle)
  double soft;         // edge width, tangent units
  glm::dvec3 radiance;
};

double boxMask(const SoftBox& b, const glm::dvec3& d) {
  const glm::dvec3 a = glm::normalize(b.axis);
  const double c = glm::dot(d, a);
  if (c <= 0.0) return 0.0;
  const glm::dvec3 right = glm::normalize(glm::cross(glm::dvec3(0, 1, 0), a));
  const glm::dvec3 up = glm::cross(a, right);
  const double x = glm::dot(d, right) / c, y = glm::dot(d, up) / c;
  // rounded rectangle distance (negative inside), smooth edge of width `soft`
  const double r = 0.5 * std::min(b.halfW, b.halfH);
  const double qx = std::abs(x) - b.halfW + r, qy = std::abs(y) - b.halfH + r;
  const double dist = std::hypot(std::max(qx, 0.0), std::max(qy, 0.0)) + std::min(std::max(qx, qy), 0.0) - r;
  const double t = glm::clamp(0.5 - dist / b.soft, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

}  // namespace

EnvironmentMap makeStudioEnvironment(int width) {
  const int w = std::max(8, width), h = std::max(4, width / 2);
  // Radiances in the scene's linear units: the key alone gives E_d of about 0.2 facing it,
  // so the studio and the default directional light (E = 1) are of similar weight.
  const SoftBox boxes[] = {
      {{1.0, 0.9, 1.1}, 0.45, 0.35, 0.12, {3.5, 3.3, 3.0}},    // key: above right, in front
      {{-1.2, 0.15, 0.9}, 0.5, 0.6, 0.3, {0.6, 0.63, 0.7}},    // fill: left, cooler, very soft
      {{-0.6, 0.5, -1.0}, 0.12, 0.7, 0.06, {4.0, 4.0, 4.0}},   // rim: a tall strip behind left
  };
  EnvironmentMap env;
  env.source = "<studio>";
  env.equirect = Image(w, h, 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const glm::dvec3 d = equirectDirection((x + 0.5) / w, (y + 0.5) / h);
      // dark gradient: ceiling 0.05, horizon 0.03, floor 0.01
      const double t = 0.5 + 0.5 * d.y;
      glm::dvec3 c = glm::mix(glm::dvec3(0.010, 0.010, 0.011), glm::dvec3(0.030, 0.030, 0.033),
                              glm::smoothstep(0.35, 0.5, t)) +
                     glm::dvec3(0.02, 0.02, 0.022) * glm::smoothstep(0.5, 1.0, t);
      for (const SoftBox& b : boxes) c += b.radiance * boxMask(b, d);
      float* px = env.equirect.at(x, y);
      px[0] = float(c.r); px[1] = float(c.g); px[2] = float(c.b); px[3] = 1.0f;
    }
  return env;
}

const glm::dvec3 kSkySunDirection = glm::normalize(
    glm::dvec3(std::sin(40.0 * kPi / 180.0) * std::cos(40.0 * kPi / 180.0), std::sin(40.0 * kPi / 180.0),
               std::cos(40.0 * kPi / 180.0) * std::cos(40.0 * kPi / 180.0)));

EnvironmentMap makeSkyEnvironment(int width) {
  const int w = std::max(8, width), h = std::max(4, width / 2);
  // Linear radiances: the sky alone gives E_d of about 0.6 facing up and 0.35 facing the horizon,
  // a sixth of a light0 sun of intensity 3 at normal incidence (clear-sky daylight: the sun is
  // some 80-85 % of the illuminance on a surface facing it).
  const glm::dvec3 zenith(0.10, 0.22, 0.62), horizon(0.62, 0.72, 0.86), ground(0.11, 0.10, 0.085);
  const glm::dvec3 glow(1.6, 1.35, 1.0);  // circumsolar aureole, warm
  EnvironmentMap env;
  env.source = "<sky>";
  env.equirect = Image(w, h, 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const glm::dvec3 d = equirectDirection((x + 0.5) / w, (y + 0.5) / h);
      const double up = std::max(d.y, 0.0);
      glm::dvec3 sky = glm::mix(horizon, zenith, std::pow(up, 0.45));
      const double angle = std::acos(glm::clamp(glm::dot(d, kSkySunDirection), -1.0, 1.0));
      sky += glow * (std::exp(-0.5 * (angle / 0.12) * (angle / 0.12)) + 0.25 * std::exp(-angle / 0.6));
      // Ground: darker away from the horizon (haze brightens it near the horizon line).
      const glm::dvec3 below = glm::mix(ground, 0.5 * (ground + horizon), std::exp(d.y * 12.0));
      const glm::dvec3 c = glm::mix(below, sky, glm::smoothstep(-0.02, 0.02, d.y));
      float* px = env.equirect.at(x, y);
      px[0] = float(c.r); px[1] = float(c.g); px[2] = float(c.b); px[3] = 1.0f;
    }
  return env;
}

EnvironmentMap loadLookEnvironment(const Look& look) {
  const std::string& path = look.path(P::env_path);
  if (!path.empty()) return loadEnvironmentMap(resolveLookPath(look, path));
  return look.i(P::env_builtin) == 1 ? makeSkyEnvironment() : makeStudioEnvironment();
}

std::string environmentKey(const Look& look) {
  const std::string& path = look.path(P::env_path);
  if (!path.empty()) return resolveLookPath(look, path);
  return look.i(P::env_builtin) == 1 ? "<sky>" : "<studio>";
}

}  // namespace eyetooth
