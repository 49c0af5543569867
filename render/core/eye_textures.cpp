#include "render/core/eye_textures.h"
#include "render/core/cache_dir.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <thread>
#include <vector>

#include <glm/glm.hpp>

#include "render/core/exr_writer.h"
#include "render/core/noise.h"
#include "shaders/common_constants.h"

namespace fs = std::filesystem;

namespace eyetooth {

// Bump when a generator's output changes, so cached files are regenerated.
constexpr int kGeneratorVersion = 2;

std::string IrisTextureParams::key() const {
  return "iris-v" + std::to_string(kGeneratorVersion) + "-c" + std::to_string(int(color)) + "-s" +
         std::to_string(seed) + "-" + std::to_string(size);
}

std::string ScleraTextureParams::key() const {
  return "sclera-v" + std::to_string(kGeneratorVersion) + "-s" + std::to_string(seed) + "-v" +
         std::to_string(int(std::lround(vascularity * 1000))) + "-" + std::to_string(size);
}

namespace {

using glm::vec3;
constexpr float kPi = float(ET_PI);

float smoothstep(float a, float b, float x) {
  const float t = std::clamp((x - a) / (b - a), 0.0f, 1.0f);
  return t * t * (3 - 2 * t);
}
vec3 mix(vec3 a, vec3 b, float t) { return a + (b - a) * t; }

// Runs fn(y) for every row on all cores; rows are independent so the result does not depend on the thread count.
void parallelRows(int height, const std::function<void(int)>& fn) {
  const int n = std::max(1u, std::min(16u, std::thread::hardware_concurrency()));
  std::vector<std::thread> threads;
  for (int t = 0; t < n; ++t)
    threads.emplace_back([&, t] {
      for (int y = t; y < height; y += n) fn(y);
    });
  for (auto& th : threads) th.join();
}

struct IrisPalette {
  vec3 stroma, fibre, collarette, crypt, pupillaryZone;
  float fibreContrast;
};

IrisPalette palette(IrisColor c) {
  switch (c) {
    case IrisColor::Blue:
      return {{0.07f, 0.13f, 0.24f}, {0.30f, 0.40f, 0.52f}, {0.30f, 0.29f, 0.24f}, {0.015f, 0.02f, 0.035f},
              {0.16f, 0.19f, 0.24f}, 1.0f};
    case IrisColor::Green:
      return {{0.06f, 0.11f, 0.05f}, {0.20f, 0.28f, 0.12f}, {0.34f, 0.24f, 0.07f}, {0.02f, 0.025f, 0.015f},
              {0.22f, 0.17f, 0.06f}, 0.8f};
    case IrisColor::Hazel:
      return {{0.09f, 0.11f, 0.05f}, {0.26f, 0.22f, 0.10f}, {0.32f, 0.18f, 0.05f}, {0.025f, 0.018f, 0.01f},
              {0.20f, 0.10f, 0.03f}, 0.7f};
    case IrisColor::Grey:
      return {{0.11f, 0.12f, 0.13f}, {0.34f, 0.36f, 0.38f}, {0.28f, 0.27f, 0.25f}, {0.02f, 0.02f, 0.025f},
              {0.18f, 0.18f, 0.18f}, 0.9f};
    case IrisColor::Brown:
    default:
      return {{0.07f, 0.035f, 0.015f}, {0.17f, 0.085f, 0.035f}, {0.22f, 0.11f, 0.04f}, {0.02f, 0.01f, 0.005f},
              {0.10f, 0.05f, 0.02f}, 0.45f};
  }
}

}  // namespace

Image generateIrisTexture(const IrisTextureParams& p) {
  const int w = std::max(64, p.size), h = std::max(16, p.size / 4);
  Image img(w, h, 4);
  const IrisPalette pal = palette(p.color);
  const uint32_t s = p.seed * 7919u + 17u;
  parallelRows(h, [&](int y) {
    // Row 0 (the top, GL's last row after upload) is the limbus, so GL's v is t.
    const float t = 1.0f - (y + 0.5f) / h;  // 0 pupil edge .. 1 limbus
    for (int x = 0; x < w; ++x) {
      const float phi = 2.0f * kPi * (x + 0.5f) / w;
      const float cx = std::cos(phi), sy = std::sin(phi);
      // Radial fibres: noise that changes fast around the circle and slowly outwards.
      const float coarse = noise::fbm3(cx * 18.0f, sy * 18.0f, t * 2.5f, 4, s);
      const float fine = noise::fbm3(cx * 70.0f, sy * 70.0f, t * 5.0f, 3, s + 1);
      const float fibres = 0.5f + 0.5f * (0.6f * coarse + 0.4f * fine);
      // Collarette: a wavy ring a third of the way out.
      const float tc = 0.30f + 0.05f * noise::fbm3(cx * 3.0f, sy * 3.0f, 0.5f, 3, s + 2);
      const float collar = std::exp(-std::pow((t - tc) / 0.035f, 2.0f));
      // Crypts: dark pits around the collarette.
      const float cryptNoise = noise::fbm3(cx * 14.0f, sy * 14.0f, t * 7.0f, 3, s + 3);
      const float cryptZone = smoothstep(tc - 0.12f, tc, t) * (1.0f - smoothstep(tc + 0.15f, tc + 0.35f, t));
      const float crypt = smoothstep(0.32f, 0.5f, cryptNoise) * cryptZone;
      // Contraction furrows: concentric dark lines in the ciliary zone.
      const float ring = std::sin(2.0f * kPi * (t * 7.0f + 0.4f * noise::fbm3(cx * 4.0f, sy * 4.0f, t, 2, s + 4)));
      const float furrow = smoothstep(0.55f, 0.7f, t) * smoothstep(0.8f, 1.0f, ring) * 0.25f;
      // Pupillary ruff at the pupil edge.
      const float ruff = 1.0f - smoothstep(0.0f, 0.05f, t);

      vec3 c = mix(pal.stroma, pal.fibre, std::clamp(fibres * pal.fibreContrast + (1 - pal.fibreContrast) * 0.4f, 0.0f, 1.0f));
      c = mix(c, pal.pupillaryZone, (1.0f - smoothstep(tc - 0.05f, tc + 0.02f, t)) * 0.6f);
      c = mix(c, pal.collarette, collar * 0.7f);
      c = mix(c, pal.crypt, crypt * 0.6f);
      c = c * (1.0f - furrow);
      c = mix(c, vec3(0.02f, 0.012f, 0.008f), ruff * 0.9f);
      float* px = img.at(x, y);
      px[0] = c.r; px[1] = c.g; px[2] = c.b;
      px[3] = std::clamp(0.5f + 0.35f * coarse + 0.3f * collar - 0.4f * crypt - 0.3f * furrow, 0.0f, 1.0f);
    }
  });
  return img;
}

namespace {

struct Vessel {
  float x, y, dirX, dirY, width, strength;
  int steps;
};

}  // namespace

Image generateScleraTexture(const ScleraTextureParams& p) {
  const int n = std::max(64, p.size);
  const float px = float(n) / 1024.0f;  // widths below are in pixels of a 1024 texture
  Image img(n, n, 4);
  const uint32_t s = p.seed * 104729u + 3u;

  // 1. Vessel density by growing branching random walks from the periphery towards the limbus.
  std::vector<float> density(size_t(n) * n, 0.0f);
  auto splat = [&](float cx, float cy, float radius, float amount) {
    const int r = int(std::ceil(radius + 1));
    for (int y = int(cy) - r; y <= int(cy) + r; ++y)
      for (int x = int(cx) - r; x <= int(cx) + r; ++x) {
        if (x < 0 || y < 0 || x >= n || y >= n) continue;
        const float d = std::hypot(x + 0.5f - cx, y + 0.5f - cy);
        const float a = amount * (1.0f - smoothstep(radius - 0.7f, radius + 0.7f, d));
        float& v = density[size_t(y) * n + x];
        v = std::max(v, a);
      }
  };
  uint32_t rng = noise::hash(s);
  auto next = [&]() { rng = noise::hash(rng + 0x9e3779b9u); return noise::rand01(rng); };
  const int trees = int(std::lround(6 + 60 * p.vascularity));
  std::vector<Vessel> stack;
  for (int i = 0; i < trees; ++i) {
    // Start at θ ≈ 80–100° (r ≈ 0.45–0.55), mostly towards the canthi (φ near 0 or π).
    const float side = next() < 0.5f ? 0.0f : kPi;
    // One draw per statement: the operands of + and * are unsequenced, so two draws in one
    // expression would leave their order to the compiler (GCC and clang both go left to right).
    const float spread = (next() - 0.5f) * 2.2f;
    const float phi = side + spread + (next() < 0.2f ? kPi * 0.5f : 0.0f);
    const float r = 0.45f + 0.1f * next();
    const float x = 0.5f * n + std::cos(phi) * r * 0.5f * n, y = 0.5f * n + std::sin(phi) * r * 0.5f * n;
    stack.push_back({x, y, -std::cos(phi), -std::sin(phi), (1.2f + 2.0f * next()) * px, 0.6f + 0.4f * next(), 0});
  }
  const float limbusR = 0.16f * 0.5f * n;  // stop a little outside the limbus (θ_L ≈ 27°)
  while (!stack.empty()) {
    Vessel v = stack.back();
    stack.pop_back();
    while (v.steps++ < 400 && v.width > 0.35f * px) {
      const float dx = v.x - 0.5f * n, dy = v.y - 0.5f * n;
      const float dist = std::hypot(dx, dy);
      if (dist < limbusR + (6.0f + 10.0f * next()) * px || dist > 0.56f * 0.5f * n) break;
      splat(v.x, v.y, v.width * 0.5f, v.strength * std::min(1.0f, 0.5f + v.width / (2.0f * px)));
      // Wander, with a pull towards the centre.
      const float turn = (next() - 0.5f) * 0.5f;
      const float c = std::cos(turn), sn = std::sin(turn);
      float ndx = v.dirX * c - v.dirY * sn, ndy = v.dirX * sn + v.dirY * c;
      ndx = 0.92f * ndx - 0.08f * dx / dist;
      ndy = 0.92f * ndy - 0.08f * dy / dist;
      const float len = std::hypot(ndx, ndy);
      v.dirX = ndx / len; v.dirY = ndy / len;
      const float step = std::max(0.5f, v.width * 0.4f);
      v.x += v.dirX * step; v.y += v.dirY * step;
      v.width *= 0.993f;
      if (next() < 0.025f && stack.size() < 4000) {
        const float sign = next() < 0.5f ? -1.0f : 1.0f;
        const float a = sign * (0.4f + 0.5f * next());
        stack.push_back({v.x, v.y, v.dirX * std::cos(a) - v.dirY * std::sin(a), v.dirX * std::sin(a) + v.dirY * std::cos(a),
                         v.width * 0.7f, v.strength * 0.9f, v.steps});
      }
    }
  }

  // 2. Colour: warm white, redder towards the canthi, vessels on top.
  const vec3 base(0.70f, 0.62f, 0.54f), canthusTint(0.66f, 0.45f, 0.40f), vesselRed(0.45f, 0.06f, 0.05f);
  parallelRows(n, [&](int y) {
    for (int x = 0; x < n; ++x) {
      // v up: row 0 (top) is GL's last row after upload.
      const float u = (x + 0.5f) / n * 2 - 1, v = 1 - (y + 0.5f) / n * 2;
      const float r = std::min(1.0f, std::hypot(u, v)), theta = r * kPi, phi = std::atan2(v, u);
      const vec3 d(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
      const float mottling = noise::fbm3(d.x * 6, d.y * 6, d.z * 6, 4, s + 11);
      vec3 c = base * (1.0f + 0.06f * mottling);
      c = mix(c, canthusTint, smoothstep(0.55f, 0.95f, std::abs(d.x)) * smoothstep(0.4f, 1.2f, theta) * 0.7f);
      const float dens = density[size_t(y) * n + x];
      c = mix(c, vesselRed, std::min(1.0f, dens) * 0.85f);
      float* o = img.at(x, y);
      o[0] = c.r; o[1] = c.g; o[2] = c.b;
    }
  });

  // 3. Bump height: structured noise plus the vessel relief extracted from the colour
  //    texture (its redness above the vessel-free base), spec 1.5.
  const float baseRedness = base.r - base.g;
  parallelRows(n, [&](int y) {
    for (int x = 0; x < n; ++x) {
      const float u = (x + 0.5f) / n * 2 - 1, v = (y + 0.5f) / n * 2 - 1;
      float* o = img.at(x, y);
      const float structured = noise::fbm3(u * 40, v * 40, 0.5f, 4, s + 21);
      const float relief = std::clamp(((o[0] - o[1]) - baseRedness) * 3.0f, 0.0f, 1.0f);
      o[3] = std::clamp(0.5f + 0.25f * structured + 0.35f * relief, 0.0f, 1.0f);
    }
  });
  return img;
}

std::string textureCacheDir() { return eyetoothCacheDir("textures"); }

namespace {

// Stored exactly: 32-bit float RGBA (the generators' own precision), so a cold cache (the
// generated image) and a warm one (the file read back) give bit-identical textures and so
// bit-identical frames (docs/TURNTABLE.md). A half-float cache once made 24 of 24 frames of a
// cold turntable differ from a warm one. The "f32" in the name keeps old half files unused.
Image cached(const std::string& key, const std::function<Image()>& generate) {
  const std::string dir = textureCacheDir();
  const std::string path = dir.empty() ? "" : dir + "/" + key + ".f32.exr";
  std::error_code ec;
  if (!path.empty() && fs::exists(path, ec)) {
    try {
      return readImage(path);
    } catch (const std::exception&) {
      // a damaged cache entry is regenerated below
    }
  }
  Image img = generate();
  if (!path.empty()) {
    try {
      fs::create_directories(dir, ec);
      ExrWriteOptions o;
      // Uncompressed: generated noise in float barely compresses (the 1024² sclera: 13 of 16 MB
      // with zip), and inflating it was ~0.1 s of every still that reads it (docs/PERFORMANCE.md).
      o.compression = "none";
      writeExrLayers(path, {{"", &img, {"R", "G", "B", "A"}, {0, 1, 2, 3}, true}}, o);
    } catch (const std::exception&) {
      // an unwritable cache only costs time
    }
  }
  return img;
}

}  // namespace

Image cachedIrisTexture(const IrisTextureParams& p) {
  return cached(p.key(), [&] { return generateIrisTexture(p); });
}
Image cachedScleraTexture(const ScleraTextureParams& p) {
  return cached(p.key(), [&] { return generateScleraTexture(p); });
}

}  // namespace eyetooth
