#include "render/core/eye_fit.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <numeric>
#include <unordered_map>

namespace eyetooth {

namespace {

// Vertices welded by position (UV seams split them in files), with a third of each adjacent
// triangle's area, neighbours, and whether they lie on an open edge.
struct Surface {
  std::vector<glm::dvec3> p;
  std::vector<double> area;
  std::vector<std::vector<uint32_t>> nb;
  std::vector<char> boundary;
};

struct Vec3Hash {
  size_t operator()(const glm::vec3& v) const {
    uint32_t b[3];
    std::memcpy(b, &v, sizeof b);
    return (size_t(b[0]) * 73856093u) ^ (size_t(b[1]) * 19349663u) ^ (size_t(b[2]) * 83492791u);
  }
};

// The meshes' vertices within maxDist of `near` (all with maxDist <= 0), welded.
Surface weld(const std::vector<const MeshData*>& meshes, const glm::dvec3& near, double maxDist) {
  Surface s;
  std::unordered_map<glm::vec3, uint32_t, Vec3Hash> ids;
  std::map<std::pair<uint32_t, uint32_t>, int> edges;
  for (const MeshData* m : meshes) {
    if (!m) continue;
    std::vector<int64_t> id(m->positions.size(), -1);
    for (size_t i = 0; i < m->positions.size(); ++i) {
      const glm::vec3& v = m->positions[i];
      if (maxDist > 0.0 && glm::length(glm::dvec3(v) - near) > maxDist) continue;
      auto [it, added] = ids.emplace(v, uint32_t(s.p.size()));
      if (added) s.p.push_back(glm::dvec3(v));
      id[i] = it->second;
    }
    s.area.resize(s.p.size(), 0.0);
    s.nb.resize(s.p.size());
    for (size_t t = 0; t + 2 < m->indices.size(); t += 3) {
      int64_t v[3];
      bool ok = true;
      for (int k = 0; k < 3; ++k) {
        const uint32_t i = m->indices[t + size_t(k)];
        v[k] = i < id.size() ? id[i] : -1;
        ok = ok && v[k] >= 0;
      }
      if (!ok || v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) continue;
      const double a = 0.5 * glm::length(glm::cross(s.p[size_t(v[1])] - s.p[size_t(v[0])], s.p[size_t(v[2])] - s.p[size_t(v[0])]));
      for (int k = 0; k < 3; ++k) {
        const uint32_t x = uint32_t(v[k]), y = uint32_t(v[(k + 1) % 3]);
        s.area[x] += a / 3.0;
        ++edges[{std::min(x, y), std::max(x, y)}];
      }
    }
  }
  s.boundary.assign(s.p.size(), 0);
  for (const auto& [e, n] : edges) {
    s.nb[e.first].push_back(e.second);
    s.nb[e.second].push_back(e.first);
    if (n == 1) s.boundary[e.first] = s.boundary[e.second] = 1;
  }
  // Points without triangles (a point cloud) weigh as much as the average vertex.
  double total = std::accumulate(s.area.begin(), s.area.end(), 0.0);
  const double mean = total > 0.0 ? total / double(s.p.size()) : 1.0;
  for (double& a : s.area)
    if (!(a > 0.0)) a = mean;
  return s;
}

// Weighted algebraic sphere (|p|^2 = 2 c.p + d, d = r^2 - |c|^2) through the points with keep[i].
bool fitSphere(const Surface& s, const std::vector<char>& keep, glm::dvec3& c, double& r) {
  double a[4][5] = {};
  size_t n = 0;
  const glm::dvec3 o = s.p.empty() ? glm::dvec3(0.0) : s.p[0];  // conditioning: fit about a nearby point
  for (size_t i = 0; i < s.p.size(); ++i) {
    if (!keep[i]) continue;
    const glm::dvec3 p = s.p[i] - o;
    const double w = s.area[i];
    const double row[4] = {2 * p.x, 2 * p.y, 2 * p.z, 1.0};
    const double rhs = glm::dot(p, p);
    for (int j = 0; j < 4; ++j) {
      for (int k = 0; k < 4; ++k) a[j][k] += w * row[j] * row[k];
      a[j][4] += w * row[j] * rhs;
    }
    ++n;
  }
  if (n < 10) return false;
  for (int col = 0; col < 4; ++col) {  // Gaussian elimination with partial pivoting
    int piv = col;
    for (int j = col + 1; j < 4; ++j)
      if (std::abs(a[j][col]) > std::abs(a[piv][col])) piv = j;
    if (std::abs(a[piv][col]) < 1e-300) return false;
    for (int k = 0; k < 5; ++k) std::swap(a[col][k], a[piv][k]);
    for (int j = 0; j < 4; ++j) {
      if (j == col) continue;
      const double f = a[j][col] / a[col][col];
      for (int k = col; k < 5; ++k) a[j][k] -= f * a[col][k];
    }
  }
  const glm::dvec3 cl(a[0][4] / a[0][0], a[1][4] / a[1][1], a[2][4] / a[2][2]);
  const double r2 = a[3][4] / a[3][3] + glm::dot(cl, cl);
  if (!(r2 > 0.0) || !std::isfinite(r2)) return false;
  c = cl + o;
  r = std::sqrt(r2);
  return true;
}

// Unit eigenvector of the smallest eigenvalue of a symmetric 3x3 matrix (Jacobi rotations).
glm::dvec3 smallestEigenvector(glm::dmat3 a) {
  glm::dmat3 v(1.0);
  for (int sweep = 0; sweep < 50; ++sweep) {
    double off = 0.0;
    for (int p = 0; p < 3; ++p)
      for (int q = p + 1; q < 3; ++q) off += a[p][q] * a[p][q];
    if (off < 1e-30) break;
    for (int p = 0; p < 3; ++p)
      for (int q = p + 1; q < 3; ++q) {
        if (std::abs(a[p][q]) < 1e-300) continue;
        const double theta = 0.5 * (a[q][q] - a[p][p]) / a[p][q];
        const double t = (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
        glm::dmat3 j(1.0);
        j[p][p] = c, j[q][q] = c, j[q][p] = s, j[p][q] = -s;  // glm: j[col][row]
        a = glm::transpose(j) * a * j;
        v = v * j;
      }
  }
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (a[i][i] < a[k][k]) k = i;
  return glm::normalize(v[k]);
}

// Normal of the least-squares plane through points (nullopt when they are nearly collinear).
std::optional<glm::dvec3> planeNormal(const std::vector<glm::dvec3>& pts) {
  if (pts.size() < 6) return std::nullopt;
  glm::dvec3 m(0.0);
  for (const auto& p : pts) m += p;
  m /= double(pts.size());
  glm::dmat3 cov(0.0);
  for (const auto& p : pts) cov += glm::outerProduct(p - m, p - m);
  glm::dvec3 n = smallestEigenvector(cov);
  // The two larger spreads must both be real (a ring, not a line).
  const glm::dvec3 t1 = glm::normalize(glm::cross(n, std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
  const glm::dvec3 t2 = glm::cross(n, t1);
  double s1 = 0, s2 = 0;
  for (const auto& p : pts) s1 += glm::dot(p - m, t1) * glm::dot(p - m, t1), s2 += glm::dot(p - m, t2) * glm::dot(p - m, t2);
  if (std::min(s1, s2) < 1e-6 * std::max(s1, s2) || !(std::max(s1, s2) > 0.0)) return std::nullopt;
  return n;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[size_t(std::clamp(q, 0.0, 1.0) * double(v.size() - 1) + 0.5)];
}

struct Sphere {
  glm::dvec3 c{0.0};
  double r = 0.0, tol = 0.0, rms = 0.0;
  size_t inliers = 0;
};

// The sphere of the sclera: least trimmed squares by area, then a tolerance band around it.
std::optional<Sphere> robustSphere(const Surface& s) {
  Sphere sp;
  std::vector<char> keep(s.p.size(), 1);
  if (!fitSphere(s, keep, sp.c, sp.r)) return std::nullopt;
  const double total = std::accumulate(s.area.begin(), s.area.end(), 0.0);
  std::vector<size_t> order(s.p.size());
  auto residual = [&](size_t i) { return std::abs(glm::length(s.p[i] - sp.c) - sp.r); };
  for (int iter = 0; iter < 40; ++iter) {
    std::iota(order.begin(), order.end(), size_t(0));
    std::vector<double> res(s.p.size());
    for (size_t i = 0; i < s.p.size(); ++i) res[i] = residual(i);
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return res[a] < res[b]; });
    std::vector<char> next(s.p.size(), 0);
    double acc = 0.0;
    for (size_t i : order) {
      if (acc >= 0.75 * total) break;
      next[i] = 1;
      acc += s.area[i];
    }
    if (next == keep) break;
    Sphere t = sp;
    if (!fitSphere(s, next, t.c, t.r)) break;
    sp = t;
    keep = next;
  }
  // Widen to every vertex within max(0.1 % r, 3 rms) of the sphere, and refit.
  for (int iter = 0; iter < 10; ++iter) {
    double sw = 0.0, se = 0.0;
    for (size_t i = 0; i < s.p.size(); ++i)
      if (keep[i]) sw += s.area[i], se += s.area[i] * residual(i) * residual(i);
    sp.rms = std::sqrt(se / std::max(sw, 1e-300));
    sp.tol = std::max(1e-3 * sp.r, 3.0 * sp.rms);
    std::vector<char> next(s.p.size(), 0);
    for (size_t i = 0; i < s.p.size(); ++i) next[i] = residual(i) <= sp.tol;
    if (next == keep) break;
    Sphere t = sp;
    if (!fitSphere(s, next, t.c, t.r)) break;
    sp.c = t.c, sp.r = t.r;
    keep = next;
  }
  sp.inliers = size_t(std::count(keep.begin(), keep.end(), 1));
  return sp;
}

}  // namespace

std::optional<EyeFit> fitEye(const EyeFitInput& in) {
  if (!in.sclera) return std::nullopt;
  const Surface sclera = weld({in.sclera}, glm::dvec3(0.0), 0.0);
  if (sclera.p.size() < 10) return std::nullopt;
  const auto sphere = robustSphere(sclera);
  if (!sphere) return std::nullopt;
  EyeFit f;
  f.centre = sphere->c;
  f.radius = sphere->r;
  f.inliers = sphere->inliers;
  f.rms = sphere->rms;
  const double r = f.radius;

  // ---- the cornea: the largest patch beyond the sphere, and its rim ----
  bool shell = false;
  Surface cornea;
  if (!in.corneas.empty()) {
    cornea = weld(in.corneas, f.centre, 1.5 * r);
    shell = cornea.p.size() >= 10;
  }
  const Surface& cs = shell ? cornea : sclera;
  std::vector<double> res(cs.p.size());
  for (size_t i = 0; i < cs.p.size(); ++i) res[i] = glm::length(cs.p[i] - f.centre) - r;
  if (shell) {  // a shell floating above the sphere: its lowest point is the rim's level
    const double base = std::max(0.0, *std::min_element(res.begin(), res.end()));
    for (double& e : res) e -= base;
  }
  std::vector<int> comp(cs.p.size(), -1);
  int best = -1;
  double bestArea = 0.0;
  for (size_t s0 = 0; s0 < cs.p.size(); ++s0) {
    if (res[s0] <= sphere->tol || comp[s0] >= 0) continue;
    const int id = int(s0);
    double a = 0.0;
    std::vector<uint32_t> stack = {uint32_t(s0)};
    comp[s0] = id;
    while (!stack.empty()) {
      const uint32_t u = stack.back();
      stack.pop_back();
      a += cs.area[u];
      for (uint32_t v : cs.nb[u])
        if (comp[v] < 0 && res[v] > sphere->tol) comp[v] = id, stack.push_back(v);
    }
    if (a > bestArea) bestArea = a, best = id;
  }
  std::vector<glm::dvec3> patch, ring;
  if (best >= 0) {
    std::vector<char> inRing(cs.p.size(), 0);
    for (size_t i = 0; i < cs.p.size(); ++i) {
      if (comp[i] != best) continue;
      patch.push_back(cs.p[i]);
      if (cs.boundary[i]) inRing[i] = 1;
      for (uint32_t v : cs.nb[i])
        if (comp[v] != best) inRing[v] = 1;
    }
    for (size_t i = 0; i < cs.p.size(); ++i)
      if (inRing[i]) ring.push_back(cs.p[i]);
  }
  glm::dvec3 axis(0.0);
  if (patch.size() >= 3) {
    glm::dvec3 pc(0.0);
    for (const auto& p : patch) pc += p;
    pc /= double(patch.size());
    if (auto n = planeNormal(ring)) {
      axis = glm::dot(*n, pc - f.centre) < 0.0 ? -*n : *n;
      f.axisFrom = shell ? "limbus ring (cornea shell)" : "limbus ring (corneal bulge)";
    } else {
      ring.clear();
    }
  } else {
    patch.clear();
  }

  // ---- the iris: where there is a disc, its plane's normal is the axis. It is the better
  // reading where both exist: on the ICT-FaceKit eyeball, which is not quite a sphere, the
  // cornea's rim tilts by 5° from the eyeball's axis of revolution, the iris disc by 0.7°. ----
  const Surface iris = in.irises.empty() ? Surface{} : weld(in.irises, f.centre, 1.5 * r);
  if (iris.p.size() >= 6) {
    glm::dvec3 a0 = axis;
    if (glm::length(a0) == 0.0) {
      glm::dvec3 ic(0.0);
      for (const auto& p : iris.p) ic += p;
      ic /= double(iris.p.size());
      if (glm::length(ic - f.centre) > 0.3 * r) a0 = glm::normalize(ic - f.centre);
    }
    if (glm::length(a0) > 0.0) {
      auto rhoAbout = [&](const glm::dvec3& p) {
        const glm::dvec3 d = p - f.centre;
        return glm::length(d - glm::dot(d, a0) * a0);
      };
      double ref = 0.0;
      for (const auto& p : ring) ref += rhoAbout(p) / double(ring.size());
      if (ring.empty())
        for (const auto& p : iris.p)
          if (glm::dot(p - f.centre, a0) > 0.3 * r) ref = std::max(ref, rhoAbout(p));
      std::vector<glm::dvec3> disc;  // the iris in front, within half the rim's radius of the axis
      for (const auto& p : iris.p)
        if (glm::dot(p - f.centre, a0) > 0.3 * r && rhoAbout(p) < 0.5 * ref) disc.push_back(p);
      auto n = planeNormal(disc);
      if (n && glm::dot(*n, a0) < 0.0) n = -*n;
      if (n && glm::dot(*n, a0) > std::cos(glm::radians(25.0))) {
        axis = *n;
        f.axisFrom = "iris disc";
      } else if (glm::length(axis) == 0.0) {
        axis = a0;
        f.axisFrom = "iris centroid";
      }
    }
  }
  if (glm::length(axis) == 0.0) {
    axis = glm::length(in.fallbackAxis) > 0.0 ? in.fallbackAxis : glm::dvec3(0, 0, 1);
    f.axisFrom = "fallback";
  }
  f.axis = glm::normalize(axis);
  auto zOf = [&](const glm::dvec3& p) { return glm::dot(p - f.centre, f.axis); };
  auto rhoOf = [&](const glm::dvec3& p) {
    const glm::dvec3 d = p - f.centre;
    return glm::length(d - glm::dot(d, f.axis) * f.axis);
  };

  if (!ring.empty()) {
    double sr = 0.0, sz = 0.0;
    for (const auto& p : ring) sr += rhoOf(p), sz += zOf(p);
    f.ringRadius = sr / double(ring.size());
    f.limbusRadius = f.ringRadius;
    f.limbusZ = sz / double(ring.size());
    f.limbusFrom = "limbus ring";
    f.apexZ = -1e300;
    for (const auto& p : patch) f.apexZ = std::max(f.apexZ, zOf(p));
  }

  // The iris plane and the disc's edge.
  std::vector<double> zs, rhos;
  for (const auto& p : iris.p)
    if (zOf(p) > 0.3 * r) zs.push_back(zOf(p)), rhos.push_back(rhoOf(p));
  if (zs.size() >= 6) {
    const double ref = f.ringRadius == f.ringRadius ? f.ringRadius : quantile(rhos, 1.0);
    std::vector<double> nearAxis;
    for (size_t i = 0; i < zs.size(); ++i)
      if (rhos[i] < 0.6 * ref) nearAxis.push_back(zs[i]);
    if (nearAxis.size() >= 3) {
      f.irisZ = quantile(nearAxis, 0.5);
      std::vector<double> disc;
      const double band = std::max(0.02 * r, 0.05);
      for (size_t i = 0; i < zs.size(); ++i)
        if (std::abs(zs[i] - f.irisZ) <= band) disc.push_back(rhos[i]);
      const double edge = quantile(disc, 0.99);
      const double slack = std::max(0.01 * r, 0.05);
      if (edge == edge && edge > 0.1 * r && !(edge >= f.ringRadius - slack)) {
        // The iris ends inside the cornea's rim: the limbus is there, at the cornea surface's height.
        f.limbusRadius = edge;
        f.limbusFrom = "iris disc";
        std::vector<glm::dvec2> band2;  // (rho, z) of the cornea surface near the edge
        for (const auto& p : patch)
          if (std::abs(rhoOf(p) - edge) < 0.06 * r) band2.push_back({rhoOf(p), zOf(p)});
        if (band2.size() >= 3) {
          // z = a + b rho, least squares, at rho = edge
          double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
          for (const auto& q : band2) n += 1, sx += q.x, sy += q.y, sxx += q.x * q.x, sxy += q.x * q.y;
          const double det = n * sxx - sx * sx;
          const double b = std::abs(det) > 1e-12 ? (n * sxy - sx * sy) / det : 0.0;
          f.limbusZ = (sy - b * sx) / n + b * edge;
        } else {
          f.limbusZ = std::sqrt(std::max(0.0, r * r - edge * edge));
          f.apexZ = NAN;  // no cornea over the iris: the parameters shape it
        }
      }
      if (f.limbusZ == f.limbusZ) f.irisZ = std::min(f.irisZ, f.limbusZ);
    }
  }
  return f;
}

EyeGeometry eyeGeometryFromFit(const EyeFit& f, const EyeGeometry& parameters) {
  EyeGeometry g = parameters;
  g.scleraRadius = f.radius;
  if (!std::isfinite(f.limbusRadius)) return g;
  g.limbusRadius = f.limbusRadius;
  g.limbusZFixed = f.limbusZ;
  if (f.hasCornea()) {
    // Keep the cap shallower than the ellipsoid's equator (p h^2 < r_L^2), where R would stop
    // being the near root, and at least a twentieth of the limbus radius.
    const double p = g.p(), rl = g.limbusRadius;
    const double h = std::clamp(f.apexZ - f.limbusZ, 0.05 * rl, 0.9 * rl / std::sqrt(p));
    g.corneaApexRadius = (p * h * h + rl * rl) / (2.0 * h);
  }
  if (std::isfinite(f.irisZ)) g.irisZFixed = f.irisZ;
  return g;
}

}  // namespace eyetooth
