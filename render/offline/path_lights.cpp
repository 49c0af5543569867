#include "render/offline/path_lights.h"

#include <algorithm>
#include <cmath>

#include "render/core/params.h"

namespace eyetooth::pathtrace {


std::vector<TracerLight> tracerLights(const Look& look, const dvec3& subjectCentre) {
  std::vector<TracerLight> out;
  for (const LightParams& L : kLightParams) {
    if (!look.b(L.enabled)) continue;
    TracerLight t;
    t.directional = look.i(L.type) == 0;
    t.E = dvec3(look.v3(L.color)) * double(look.f(L.intensity));
    const double half = 0.5 * double(look.f(L.softness)) * kPi / 180.0;
    if (t.directional) {
      t.dir = glm::normalize(dvec3(look.v3(L.position)));
      if (half > 1e-6) {
        t.cosHalf = std::cos(half);
        // The cone's irradiance at normal incidence: Le pi sin^2(half) = pi E.
        t.Le = t.E / std::pow(std::sin(half), 2.0);
      }
    } else {
      t.pos = dvec3(look.v3(L.position));
      if (half > 1e-6) {
        t.radius = glm::length(t.pos - subjectCentre) * std::tan(half);
        // A sphere of radius r and radiance Le has intensity Le pi r^2 = pi E.
        if (t.radius > 0.0) t.Le = t.E / (t.radius * t.radius);
      }
    }
    out.push_back(t);
  }
  return out;
}


dvec3 sampleCone(const dvec3& axis, double cosMax, double u1, double u2) {
  const double c = 1.0 - u1 * (1.0 - cosMax), s = std::sqrt(std::max(0.0, 1.0 - c * c)), phi = 2.0 * kPi * u2;
  dvec3 t, b;
  sampling::frame(axis, t, b);
  return glm::normalize(t * (s * std::cos(phi)) + b * (s * std::sin(phi)) + axis * c);
}

LightSample sampleLight(const TracerLight& L, const dvec3& p, double u1, double u2) {
  LightSample s;
  if (L.directional) {
    if (L.delta()) {
      s.l = L.dir;
      s.value = kPi * L.E;
    } else {
      s.l = sampleCone(L.dir, L.cosHalf, u1, u2);
      s.pdf = 1.0 / (2.0 * kPi * (1.0 - L.cosHalf));
      s.value = L.Le;
    }
    s.valid = true;
    return s;
  }
  const dvec3 d = L.pos - p;
  const double d2 = glm::dot(d, d), dist = std::sqrt(d2);
  if (L.delta()) {
    s.l = d / dist;
    s.dist = dist;
    s.value = kPi * L.E / std::max(d2, 1e-12);
    s.valid = true;
    return s;
  }
  if (dist <= L.radius * 1.0001) return s;  // inside the light: no direct light here
  const double sinMax = L.radius / dist, cosMax = std::sqrt(std::max(0.0, 1.0 - sinMax * sinMax));
  s.l = sampleCone(d / dist, cosMax, u1, u2);
  // Distance to the sphere's near surface along l.
  const double b = glm::dot(s.l, d), c = d2 - L.radius * L.radius, disc = std::max(0.0, b * b - c);
  s.dist = b - std::sqrt(disc);
  s.pdf = 1.0 / (2.0 * kPi * (1.0 - cosMax));
  s.value = L.Le;
  s.valid = true;
  return s;
}

// Radiance of lights met by the ray (o, d) before tMax (kInf: the ray escaped), with the pdf
// sampleLight would have given that direction (for MIS). Delta lights are never met.
dvec3 lightsAlong(const std::vector<TracerLight>& lights, const dvec3& o, const dvec3& d, double tMax, double& pdfSum) {
  dvec3 out(0.0);
  pdfSum = 0.0;
  for (const TracerLight& L : lights) {
    if (L.delta()) continue;
    if (L.directional) {
      if (std::isinf(tMax) && glm::dot(d, L.dir) >= L.cosHalf) {
        out += L.Le;
        pdfSum += 1.0 / (2.0 * kPi * (1.0 - L.cosHalf));
      }
      continue;
    }
    const dvec3 oc = L.pos - o;
    const double b = glm::dot(oc, d), c = glm::dot(oc, oc) - L.radius * L.radius;
    if (c <= 0.0) continue;  // inside
    const double disc = b * b - c;
    if (disc < 0.0 || b <= 0.0) continue;
    const double t = b - std::sqrt(disc);
    if (t > 0.0 && t < tMax) {
      out += L.Le;
      const double dist = std::sqrt(glm::dot(oc, oc)), sinMax = L.radius / dist;
      pdfSum += 1.0 / (2.0 * kPi * (1.0 - std::sqrt(std::max(0.0, 1.0 - sinMax * sinMax))));
    }
  }
  return out;
}


}  // namespace eyetooth::pathtrace
