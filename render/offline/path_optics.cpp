#include "render/offline/path_optics.h"

#include <algorithm>
#include <cmath>

#include "render/offline/light_stage.h"

namespace eyetooth {

double dielectricFresnel(double cosI, double eta) {
  cosI = std::clamp(cosI, 0.0, 1.0);
  const double sin2T = eta * eta * (1.0 - cosI * cosI);
  if (sin2T >= 1.0) return 1.0;
  const double cosT = std::sqrt(1.0 - sin2T);
  // eta = n1 / n2: r_s = (n1 cosI - n2 cosT) / (n1 cosI + n2 cosT), divided through by n2.
  const double rs = (eta * cosI - cosT) / (eta * cosI + cosT);
  const double rp = (cosI - eta * cosT) / (cosI + eta * cosT);
  return 0.5 * (rs * rs + rp * rp);
}

EyeHit eyeballIntersect(const EyeGeometry& g, const glm::dvec3& o, const glm::dvec3& d, double tMin) {
  EyeHit best;
  double tBest = 1e300;
  const double lz = g.limbusZ();
  // Sclera: |o + t d| = R, the part behind the limbus plane.
  const double R = g.scleraRadius, b = glm::dot(o, d), c = glm::dot(o, o) - R * R, disc = b * b - c;
  if (disc >= 0.0) {
    const double s = std::sqrt(disc);
    for (double t : {-b - s, -b + s}) {
      if (t <= tMin || t >= tBest) continue;
      const glm::dvec3 q = o + t * d;
      if (q.z >= lz) continue;
      tBest = t;
      best = {true, false, t, q / R};
      break;
    }
  }
  if (auto tc = corneaRayT(g, o, d, tMin); tc && *tc < tBest) {
    const glm::dvec3 q = o + *tc * d;
    best = {true, true, *tc, g.corneaNormal(q)};
  }
  return best;
}

namespace {

void perpendicularFrame(const glm::dvec3& l, glm::dvec3& e1, glm::dvec3& e2) {
  e1 = std::abs(l.x) < 0.9 ? glm::normalize(glm::cross(l, glm::dvec3(1, 0, 0))) : glm::normalize(glm::cross(l, glm::dvec3(0, 1, 0)));
  e2 = glm::cross(l, e1);
}

}  // namespace

bool refractedBeamHit(const EyeGeometry& g, double ior, const glm::dvec3& x, const glm::dvec3& l, double a, double b,
                      glm::dvec2& hitXY, glm::dvec3* corneaPoint, double* transmission) {
  glm::dvec3 e1, e2;
  perpendicularFrame(l, e1, e2);
  const double back = 4.0 * (g.scleraRadius + g.corneaApexRadius);
  const glm::dvec3 o = x + l * back + e1 * a + e2 * b, d = -l;
  const EyeHit eh = eyeballIntersect(g, o, d, 0.0);
  if (!eh.hit || !eh.cornea) return false;  // the sclera is in the way (or nothing)
  const glm::dvec3 q = o + d * eh.t;
  const auto t = refractRay(d, eh.normal, 1.0 / ior);
  if (!t || t->z >= 0.0) return false;
  const double s = (g.irisZ() - q.z) / t->z;
  if (s <= 0.0) return false;
  hitXY = glm::dvec2(q.x + s * t->x, q.y + s * t->y);
  if (corneaPoint) *corneaPoint = q;
  if (transmission) *transmission = 1.0 - dielectricFresnel(-glm::dot(d, eh.normal), 1.0 / ior);
  return true;
}

CausticPath refractedLightPath(const EyeGeometry& g, double ior, const glm::dvec3& x, const glm::dvec3& l) {
  CausticPath out;
  const glm::dvec2 target(x.x, x.y);
  glm::dvec3 e1, e2;
  perpendicularFrame(l, e1, e2);
  // Start from the straight line through x (a = b = 0) and solve F(a, b) = x's (x, y).
  double a = 0.0, b = 0.0;
  const double hStep = 1e-4;  // mm
  glm::dvec2 f;
  for (int it = 0; it < 20; ++it) {
    if (!refractedBeamHit(g, ior, x, l, a, b, f)) {
      // Off the cap: pull the guess back towards the axis of the eye once.
      if (it > 0) return out;
      const glm::dvec3 axisPoint(0.0, 0.0, g.apexZ());
      const glm::dvec3 rel = axisPoint - x;
      a = 0.5 * glm::dot(rel, e1);
      b = 0.5 * glm::dot(rel, e2);
      if (!refractedBeamHit(g, ior, x, l, a, b, f)) return out;
    }
    glm::dvec2 fa0, fa1, fb0, fb1;
    if (!refractedBeamHit(g, ior, x, l, a - hStep, b, fa0) || !refractedBeamHit(g, ior, x, l, a + hStep, b, fa1) ||
        !refractedBeamHit(g, ior, x, l, a, b - hStep, fb0) || !refractedBeamHit(g, ior, x, l, a, b + hStep, fb1))
      return out;
    const glm::dvec2 ja = (fa1 - fa0) / (2.0 * hStep), jb = (fb1 - fb0) / (2.0 * hStep);
    const double det = ja.x * jb.y - jb.x * ja.y;
    if (std::abs(det) < 1e-9) return out;
    const glm::dvec2 r = f - target;
    if (glm::length(r) < 1e-6) {
      glm::dvec3 q;
      double T = 0.0;
      refractedBeamHit(g, ior, x, l, a, b, f, &q, &T);
      out.found = true;
      out.corneaPoint = q;
      out.transmission = T;
      out.irradianceGain = 1.0 / std::abs(det);
      return out;
    }
    // Newton step, limited to 2 mm.
    glm::dvec2 step((jb.y * r.x - jb.x * r.y) / det, (-ja.y * r.x + ja.x * r.y) / det);
    const double len = glm::length(step);
    if (len > 2.0) step *= 2.0 / len;
    a -= step.x;
    b -= step.y;
  }
  return out;
}

DiffusionProfile3 DiffusionProfile3::fromMedium(const Medium& m, double scale) {
  DiffusionProfile3 p;
  const glm::dvec3 ld = diffuseMeanFreePath(m), A = diffusionAlbedo(m);
  for (int c = 0; c < 3; ++c) {
    p.channel[c] = DiffusionProfile::fromMedium(ld[c], A[c], scale);
    p.maxRadius = std::max(p.maxRadius, p.channel[c].radiusFor(0.999));
    for (int i = 0; i <= kTable; ++i) p.radiusTable[c][i] = p.channel[c].radiusFor(std::min(0.999, double(i) / kTable));
  }
  return p;
}

double DiffusionProfile3::sampleRadius(int c, double u) const {
  const double x = std::clamp(u, 0.0, 1.0) * kTable;
  const int i = std::min(int(x), kTable - 1);
  return radiusTable[c][i] + (x - i) * (radiusTable[c][i + 1] - radiusTable[c][i]);
}

glm::vec3 bakeAlbedoForPath(ShadingModel model, const Look& look) { return bakeAlbedo(model, look); }

}  // namespace eyetooth
