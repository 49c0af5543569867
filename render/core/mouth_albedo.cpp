#include "render/core/mouth_albedo.h"

#include <algorithm>
#include <cmath>

#include "render/core/params.h"

namespace eyetooth {

namespace {

float fract(float x) { return x - std::floor(x); }
glm::vec3 fract(const glm::vec3& v) { return v - glm::floor(v); }

// teeth.frag's hash12 (Hoskins, "Hash without Sine").
float hash12(const glm::vec2& p) {
  glm::vec3 p3 = fract(glm::vec3(p.x, p.y, p.x) * 0.1031f);
  p3 += glm::dot(p3, glm::vec3(p3.y, p3.z, p3.x) + 33.33f);
  return fract((p3.x + p3.y) * p3.z);
}

float valueNoise(const glm::vec3& p) {
  const glm::vec3 i = glm::floor(p);
  glm::vec3 f = p - i;
  f = f * f * (3.0f - 2.0f * f);
  const glm::vec2 ixy(i.x, i.y);
  auto n = [&](float dx, float dy, float dz) { return hash12(ixy + glm::vec2(dx, dy) + (i.z + dz) * 17.0f); };
  const float n000 = n(0, 0, 0), n100 = n(1, 0, 0), n010 = n(0, 1, 0), n110 = n(1, 1, 0);
  const float n001 = n(0, 0, 1), n101 = n(1, 0, 1), n011 = n(0, 1, 1), n111 = n(1, 1, 1);
  auto mix = [](float a, float b, float t) { return a + (b - a) * t; };
  return mix(mix(mix(n000, n100, f.x), mix(n010, n110, f.x), f.y), mix(mix(n001, n101, f.x), mix(n011, n111, f.x), f.y),
             f.z);
}

float smoothstep(float a, float b, float x) {
  const float t = std::clamp((x - a) / (b - a), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

}  // namespace

void toothCrownAt(const SceneDentition& d, const glm::vec2& crownUv, const glm::vec3& pObj, bool isTooth, float& h,
                  float& toothId) {
  // teeth.frag: procedural = teethUv ? isTooth : proceduralUv.
  const bool procedural = d.teethUv ? isTooth : d.proceduralUv;
  const int arch = procedural ? (crownUv.x < 0.5f ? 0 : 1) : (pObj.y >= d.archY.y ? 0 : 1);
  h = procedural ? crownUv.y
                 : (arch == 0 ? (d.archY.z - pObj.y) / std::max(d.archY.z - d.archY.y, 1e-3f)
                              : (pObj.y - d.archY.x) / std::max(d.archY.y - d.archY.x, 1e-3f));
  h = std::clamp(h, 0.0f, 1.0f);
  toothId = procedural ? crownUv.x : std::floor(std::atan2(pObj.x, pObj.z) * 4.5f) / 28.0f;
}

glm::vec3 toothAlbedoAt(const Look& look, const glm::vec3& pObj, float h, float toothId) {
  const float shade = 0.94f + 0.12f * hash12(glm::vec2(toothId * 97.0f, 3.1f));
  glm::vec3 c = glm::mix(look.v3(P::teeth_dentin_color), look.v3(P::teeth_enamel_color), smoothstep(0.1f, 0.55f, h)) * shade;
  const float edge = smoothstep(0.82f, 0.98f, h) * look.f(P::teeth_edge_translucency);
  c = glm::mix(c, glm::vec3(0.34f, 0.37f, 0.42f) * glm::dot(c, glm::vec3(0.33f)) * 2.2f, edge * 0.7f);
  const float perikymata = 0.5f + 0.5f * std::sin(pObj.y * 9.0f + valueNoise(pObj * 2.0f) * 3.0f);
  c *= 0.985f + 0.015f * perikymata;
  c *= 0.92f + 0.08f * valueNoise(pObj * 1.5f);
  c = glm::mix(c, glm::vec3(0.45f, 0.32f, 0.15f), look.f(P::teeth_stain) * (1.0f - smoothstep(0.0f, 0.35f, h)) * 0.8f);
  return c;
}

glm::vec3 mouthTissueAlbedoAt(const glm::vec3& tissue, const glm::vec3& pObj) {
  return tissue * (0.9f + 0.2f * valueNoise(pObj * 0.8f));
}

}  // namespace eyetooth
