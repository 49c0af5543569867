#include "render/core/lash_strands.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "render/core/params.h"

namespace eyetooth {

namespace {

// PCG3D (Jarzynski & Olano 2020), as lashPcg3 in common_lashes.glsl (uint arithmetic mod 2^32).
glm::uvec3 pcg3(glm::uvec3 v) {
  v = v * 1664525u + 1013904223u;
  v.x += v.y * v.z;
  v.y += v.z * v.x;
  v.z += v.x * v.y;
  v ^= v >> 16u;
  v.x += v.y * v.z;
  v.y += v.z * v.x;
  v.z += v.x * v.y;
  return v;
}

glm::vec4 strandRandom(float i, float card) {
  const glm::uvec3 h = pcg3(glm::uvec3(uint32_t(int(i) + 1048576), uint32_t(int(card) + 4096), 7u));
  const glm::uvec3 g = pcg3(glm::uvec3(h.z, h.x, h.y) ^ 0x9e3779b9u);
  return glm::vec4(float(h.x), float(h.y), float(g.x), float(g.y)) * (1.0f / 4294967296.0f);
}

float smoothstep(float a, float b, float x) {
  const float t = std::clamp((x - a) / (b - a), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

}  // namespace

LashStrandParams LashStrandParams::fromLook(const Look& look) {
  LashStrandParams p;
  p.density = look.f(P::eyelashes_density);
  p.lowerDensity = look.f(P::eyelashes_lower_density);
  p.spread = look.f(P::eyelashes_spread);
  p.thickness = look.f(P::eyelashes_thickness);
  return p;
}

float lashCoverage(const glm::vec4& c, const glm::vec2& footprint, const LashStrandParams& p) {
  const bool lower = c.w < 0.0f;
  const float density = std::max(p.density * (lower ? p.lowerDensity : 1.0f), 1e-3f);
  const float spread = p.spread, thickness = p.thickness * (lower ? 0.8f : 1.0f);
  const float fw = std::max(footprint.x, 1e-4f), ft = std::max(footprint.y, 1e-4f);
  const float ends = smoothstep(0.0f, 0.18f, c.z) * smoothstep(1.0f, 0.82f, c.z);
  const float first = std::floor((c.x - 1.5f * spread) * density) - 1.0f;
  float transmit = 1.0f;
  for (int k = 0; k < 12; ++k) {
    const float i = first + float(k);
    if (i > (c.x + 1.5f * spread) * density + 1.0f) break;
    const glm::vec4 h = strandRandom(i, c.w);
    const float len = (0.6f + 0.4f * h.y) * (0.45f + 0.55f * ends) * (lower ? 0.75f : 1.0f);
    const float t = c.y / len;
    if (t > 1.0f + ft / len) continue;
    const float lean = (2.0f * h.z - 1.0f) * spread, curl = (2.0f * h.w - 1.0f) * 0.5f * spread;
    const float centre = (i + 0.15f + 0.7f * h.x) / density + lean * t + curl * t * t;
    const float hw = 0.5f * thickness * (1.0f - 0.8f * std::pow(std::clamp(t, 0.0f, 1.0f), 1.5f));
    const float d = std::abs(c.x - centre);
    float cov = std::clamp((std::min(d + 0.5f * fw, hw) - std::max(d - 0.5f * fw, -hw)) / fw, 0.0f, 1.0f);
    cov *= std::clamp((1.0f - t) * len / ft + 0.5f, 0.0f, 1.0f);
    transmit *= 1.0f - cov;
  }
  return 1.0f - transmit;
}

}  // namespace eyetooth
