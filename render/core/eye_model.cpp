#include "render/core/eye_model.h"

#include <cmath>

#include "render/core/params.h"
#include "shaders/common_constants.h"

namespace eyetooth {

EyeGeometry EyeGeometry::fromLook(const Look& look) {
  EyeGeometry g;
  g.scleraRadius = look.f(P::eye_sclera_radius);
  g.corneaApexRadius = look.f(P::eye_cornea_apex_radius);
  g.corneaEccentricity = look.f(P::eye_cornea_eccentricity);
  g.limbusRadius = look.f(P::eye_limbus_radius);
  g.irisDepth = look.f(P::eye_iris_depth);
  return g;
}

double EyeGeometry::limbusZ() const {
  if (std::isfinite(limbusZFixed)) return limbusZFixed;
  const double r = std::min(limbusRadius, scleraRadius * 0.95);
  return std::sqrt(scleraRadius * scleraRadius - r * r);
}

double EyeGeometry::corneaDepthAt(double rho) const {
  // p z² − 2 R z + ρ² = 0, the root nearest the apex. The ranges in the look
  // table keep R² − p ρ² > 0 at the limbus.
  const double R = corneaApexRadius;
  return (R - std::sqrt(std::max(0.0, R * R - p() * rho * rho))) / p();
}

double EyeGeometry::capHeight() const { return corneaDepthAt(limbusRadius); }

double EyeGeometry::irisZ() const {
  return std::min(std::isfinite(irisZFixed) ? irisZFixed : apexZ() - irisDepth, limbusZ());
}

glm::dvec3 EyeGeometry::corneaNormal(const glm::dvec3& q) const {
  const double za = apexZ() - q.z;
  return glm::normalize(glm::dvec3(q.x, q.y, corneaApexRadius - p() * za));
}

std::optional<double> corneaRayT(const EyeGeometry& g, const glm::dvec3& o, const glm::dvec3& d, double tMin) {
  // Substitute o + t d into p z_a² − 2 R z_a + x² + y² = 0 with z_a = apexZ − z.
  const double p = g.p(), R = g.corneaApexRadius, A = g.apexZ() - o.z;
  const double a = p * d.z * d.z + d.x * d.x + d.y * d.y;
  const double b = -2.0 * p * A * d.z + 2.0 * R * d.z + 2.0 * (o.x * d.x + o.y * d.y);
  const double c = p * A * A - 2.0 * R * A + o.x * o.x + o.y * o.y;
  const double disc = b * b - 4.0 * a * c;
  if (disc < 0.0 || a <= 0.0) return std::nullopt;
  const double s = std::sqrt(disc);
  const double roots[2] = {(-b - s) / (2.0 * a), (-b + s) / (2.0 * a)};
  const double h = g.capHeight();
  for (double t : roots) {
    if (t <= tMin) continue;
    const double za = g.apexZ() - (o.z + t * d.z);
    // The ellipsoid beyond the cap is not cornea; the tolerance keeps the apex itself (z_a = 0
    // rounds to either sign).
    if (za < -1e-9 || za > h + 1e-9) continue;
    return t;
  }
  return std::nullopt;
}

std::optional<CorneaHit> intersectCornea(const EyeGeometry& g, const glm::dvec3& o, const glm::dvec3& d) {
  const auto t = corneaRayT(g, o, d, 0.0);
  if (!t) return std::nullopt;
  const glm::dvec3 q = o + *t * d;
  return CorneaHit{q, g.corneaNormal(q)};
}

std::optional<glm::dvec3> refractRay(const glm::dvec3& d, const glm::dvec3& n, double eta) {
  const double cosi = -glm::dot(n, d);
  const double k = 1.0 - eta * eta * (1.0 - cosi * cosi);
  if (k < 0.0) return std::nullopt;
  return glm::normalize(eta * d + (eta * cosi - std::sqrt(k)) * n);
}

std::optional<IrisHit> traceToIris(const EyeGeometry& g, double ior, const glm::dvec3& o, const glm::dvec3& d) {
  auto hit = intersectCornea(g, o, d);
  if (!hit) return std::nullopt;
  auto t = refractRay(d, hit->normal, 1.0 / ior);
  if (!t || t->z >= 0.0) return std::nullopt;
  const double s = (g.irisZ() - hit->point.z) / t->z;
  if (s <= 0.0) return std::nullopt;
  return IrisHit{hit->point, hit->point + s * *t};
}

glm::dvec3 concaveIrisNormal(const EyeGeometry& g, double x, double y, double zScale) {
  const double rho = std::min(std::sqrt(x * x + y * y), g.limbusRadius);
  const double za = g.corneaDepthAt(rho);
  const glm::dvec3 nc = glm::normalize(glm::dvec3(x, y, g.corneaApexRadius - g.p() * za));
  return glm::normalize(glm::dvec3(-nc.x, -nc.y, nc.z * zScale));
}

MeshData makeEyeballMesh(const EyeGeometry& g, int segments, int scleraRings, int corneaRings) {
  MeshData m;
  const double pi = ET_PI;
  const double thetaL = std::asin(std::min(g.limbusRadius / g.scleraRadius, 0.95));
  // Profile from the apex (ρ = 0) outwards over the cornea, then the sclera to the back pole.
  struct ProfilePoint { double rho, z, nrho, nz, v; };
  std::vector<ProfilePoint> profile;
  for (int i = 0; i <= corneaRings; ++i) {
    const double rho = g.limbusRadius * double(i) / corneaRings;
    const double z = g.apexZ() - g.corneaDepthAt(rho);
    const glm::dvec3 n = g.corneaNormal({rho, 0.0, z});
    profile.push_back({rho, z, n.x, n.z, 0.25 * i / corneaRings});
  }
  for (int i = 1; i <= scleraRings; ++i) {
    const double theta = thetaL + (pi - thetaL) * double(i) / scleraRings;
    profile.push_back({g.scleraRadius * std::sin(theta), g.scleraRadius * std::cos(theta), std::sin(theta),
                       std::cos(theta), 0.25 + 0.75 * i / scleraRings});
  }
  for (const auto& pp : profile)
    for (int s = 0; s <= segments; ++s) {
      const double phi = 2.0 * pi * s / segments;
      const double c = std::cos(phi), sn = std::sin(phi);
      m.positions.push_back(glm::vec3(float(pp.rho * c), float(pp.rho * sn), float(pp.z)));
      m.normals.push_back(glm::normalize(glm::vec3(float(pp.nrho * c), float(pp.nrho * sn), float(pp.nz))));
      m.uvs.push_back({float(s) / segments, float(pp.v)});
      m.tangents.push_back({float(-sn), float(c), 0.0f, 1.0f});
    }
  const int row = segments + 1;
  for (size_t r = 0; r + 1 < profile.size(); ++r)
    for (int s = 0; s < segments; ++s) {
      // Rings run from the apex backwards; this winding is counter-clockwise seen from outside.
      uint32_t a = uint32_t(r * row + s), b = a + 1, c = a + row, d = c + 1;
      m.indices.insert(m.indices.end(), {a, c, d, a, d, b});
    }
  return m;
}

}  // namespace eyetooth
