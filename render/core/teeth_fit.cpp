#include "render/core/teeth_fit.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <unordered_map>

namespace eyetooth {

namespace {

struct UnionFind {
  std::vector<uint32_t> parent;
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  uint32_t find(uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void join(uint32_t a, uint32_t b) { parent[find(a)] = find(b); }
};

struct PosHash {
  size_t operator()(const glm::vec3& v) const {
    uint32_t b[3];
    std::memcpy(b, &v, sizeof b);
    return (size_t(b[0]) * 73856093u) ^ (size_t(b[1]) * 19349663u) ^ (size_t(b[2]) * 83492791u);
  }
};

// Nearest-point queries against the gums' vertices and triangle centroids (a uniform grid).
class PointGrid {
public:
  PointGrid(std::vector<glm::dvec3> pts, double cell) : pts_(std::move(pts)), cell_(cell) {
    for (uint32_t i = 0; i < pts_.size(); ++i) cells_[key(cellOf(pts_[i]))].push_back(i);
  }
  // Distance to the nearest point within `reach` cells, or +inf.
  double nearest(const glm::dvec3& p, int reach = 2) const {
    const glm::ivec3 c = cellOf(p);
    double best = INFINITY;
    for (int dz = -reach; dz <= reach; ++dz)
      for (int dy = -reach; dy <= reach; ++dy)
        for (int dx = -reach; dx <= reach; ++dx) {
          auto it = cells_.find(key(c + glm::ivec3(dx, dy, dz)));
          if (it == cells_.end()) continue;
          for (uint32_t i : it->second) best = std::min(best, glm::length(pts_[i] - p));
        }
    return best;
  }

private:
  glm::ivec3 cellOf(const glm::dvec3& p) const { return glm::ivec3(glm::floor(p / cell_)); }
  static int64_t key(const glm::ivec3& c) {
    return (int64_t(c.x) & 0x1FFFFF) | ((int64_t(c.y) & 0x1FFFFF) << 21) | ((int64_t(c.z) & 0x1FFFFF) << 42);
  }
  std::vector<glm::dvec3> pts_;
  double cell_;
  std::unordered_map<int64_t, std::vector<uint32_t>> cells_;
};

// The cylinder along `axis` (not refined) through points: Kåsa's circle in the perpendicular plane.
Cylinder uprightCylinder(const std::vector<glm::dvec3>& pts, const glm::dvec3& axis) {
  const glm::dvec3 e1 = glm::normalize(glm::cross(axis, std::abs(axis.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 0, 1)));
  const glm::dvec3 e2 = glm::cross(axis, e1);
  glm::dvec3 mean(0.0);
  for (const auto& p : pts) mean += p;
  mean /= double(std::max<size_t>(pts.size(), 1));
  glm::dmat3 A(0.0);
  glm::dvec3 b(0.0);
  for (const auto& p : pts) {
    const double u = glm::dot(p - mean, e1), v = glm::dot(p - mean, e2);
    const glm::dvec3 row(u, v, 1.0);
    A += glm::outerProduct(row, row);
    b += row * -(u * u + v * v);
  }
  Cylinder c;
  c.axis = axis;
  c.point = mean;
  if (pts.size() < 3 || std::abs(glm::determinant(A)) < 1e-12) return c;
  const glm::dvec3 sol = glm::inverse(A) * b;
  const glm::dvec2 centre(-sol.x / 2, -sol.y / 2);
  c.point = mean + centre.x * e1 + centre.y * e2;
  c.radius = std::sqrt(std::max(0.0, glm::dot(centre, centre) - sol.z));
  return c;
}

// The crown coordinate of the generated dentition where its gums meet the crowns (its crowns
// start 2 mm inside the gums; measured over its 28 teeth: 0.20). Loaded teeth start there too,
// so that teeth.frag's enamel/dentin blend and incisal translucency fall on them alike.
constexpr double kGumLineCrownHeight = 0.2;

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

DentitionFit fitDentition(const std::vector<const MeshData*>& teeth, const std::vector<const MeshData*>& gums,
                          const glm::dvec3& upIn) {
  DentitionFit out;
  const glm::dvec3 up = glm::normalize(upIn);
  // All teeth vertices, numbered across the meshes.
  std::vector<glm::dvec3> P, N;
  std::vector<size_t> meshStart;
  for (const MeshData* m : teeth) {
    meshStart.push_back(P.size());
    out.uvs.emplace_back(m->positions.size(), glm::vec2(0.0f));
    for (size_t i = 0; i < m->positions.size(); ++i) {
      P.push_back(glm::dvec3(m->positions[i]));
      N.push_back(i < m->normals.size() ? glm::dvec3(m->normals[i]) : glm::dvec3(0.0));
    }
  }
  if (P.size() < 20) return out;

  // Teeth: connected components, welded by position (UV seams split vertices in files).
  UnionFind uf(P.size());
  std::unordered_map<glm::vec3, uint32_t, PosHash> firstAt;
  for (size_t k = 0; k < teeth.size(); ++k) {
    const MeshData& m = *teeth[k];
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3)
      for (int j = 0; j < 2; ++j)
        if (m.indices[t + j] < m.positions.size() && m.indices[t + j + 1] < m.positions.size())
          uf.join(uint32_t(meshStart[k] + m.indices[t + j]), uint32_t(meshStart[k] + m.indices[t + j + 1]));
    for (size_t i = 0; i < m.positions.size(); ++i) {
      auto [it, added] = firstAt.emplace(m.positions[i], uint32_t(meshStart[k] + i));
      if (!added) uf.join(uint32_t(meshStart[k] + i), it->second);
    }
  }
  std::unordered_map<uint32_t, int> compOf;
  std::vector<std::vector<uint32_t>> comps;
  for (uint32_t i = 0; i < P.size(); ++i) {
    auto [it, added] = compOf.emplace(uf.find(i), int(comps.size()));
    if (added) comps.emplace_back();
    comps[size_t(it->second)].push_back(i);
  }
  auto height = [&](const glm::dvec3& p) { return glm::dot(p, up); };
  std::vector<double> compH;
  for (const auto& c : comps) {
    double s = 0.0;
    for (uint32_t i : c) s += height(P[i]);
    compH.push_back(s / double(c.size()));
  }

  // Arches: two-means on the teeth's centroid heights; a single component is split per vertex.
  struct Group { std::vector<uint32_t> v; int arch = 0; glm::dvec3 centroid{0.0}; };
  std::vector<Group> groups;
  out.byComponents = comps.size() >= 2;
  if (out.byComponents) {
    double lo = *std::min_element(compH.begin(), compH.end()), hi = *std::max_element(compH.begin(), compH.end());
    for (int it = 0; it < 50; ++it) {
      const double split = 0.5 * (lo + hi);
      double s[2] = {0, 0};
      int n[2] = {0, 0};
      for (double h : compH) s[h >= split ? 1 : 0] += h, ++n[h >= split ? 1 : 0];
      if (!n[0] || !n[1]) break;
      const double nlo = s[0] / n[0], nhi = s[1] / n[1];
      if (nlo == lo && nhi == hi) break;
      lo = nlo, hi = nhi;
    }
    const double split = 0.5 * (lo + hi);
    for (size_t c = 0; c < comps.size(); ++c) groups.push_back({comps[c], compH[c] >= split ? 0 : 1, {}});
  } else {
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& p : P) lo = std::min(lo, height(p)), hi = std::max(hi, height(p));
    Group g[2];
    g[0].arch = 0, g[1].arch = 1;
    for (uint32_t i = 0; i < P.size(); ++i) g[height(P[i]) >= 0.5 * (lo + hi) ? 0 : 1].v.push_back(i);
    for (auto& x : g)
      if (!x.v.empty()) groups.push_back(x);
  }
  for (Group& g : groups) {
    for (uint32_t i : g.v) g.centroid += P[i];
    g.centroid /= double(g.v.size());
    // Normals out of the tooth (a file's, or a generator's, may all point in).
    size_t inward = 0;
    for (uint32_t i : g.v) inward += glm::dot(N[i], P[i] - g.centroid) < 0.0;
    if (out.byComponents && 2 * inward > g.v.size())
      for (uint32_t i : g.v) N[i] = -N[i];
  }

  // Crown height per vertex: from the gum line (where the gums touch the tooth) to the edge.
  std::vector<glm::dvec3> gumPts;
  for (const MeshData* m : gums) {
    for (const auto& p : m->positions) gumPts.push_back(glm::dvec3(p));
    for (size_t t = 0; t + 2 < m->indices.size(); t += 3)
      if (m->indices[t + 2] < m->positions.size() && m->indices[t] < m->positions.size() &&
          m->indices[t + 1] < m->positions.size())
        gumPts.push_back(glm::dvec3(m->positions[m->indices[t]] + m->positions[m->indices[t + 1]] +
                                    m->positions[m->indices[t + 2]]) / 3.0);
  }
  const PointGrid grid(gumPts, 1.5);
  std::vector<double> crownH(P.size(), 0.0);
  std::vector<double> tipSum(2, 0.0), gumSum(2, 0.0), lenSum(2, 0.0);
  std::vector<int> count(2, 0);
  for (const Group& g : groups) {
    const double sgn = g.arch == 0 ? -1.0 : 1.0;  // towards the occlusal plane
    double tip = -INFINITY, root = INFINITY;      // in "towards the occlusal plane" units
    for (uint32_t i : g.v) tip = std::max(tip, sgn * height(P[i])), root = std::min(root, sgn * height(P[i]));
    double gum = NAN;
    if (!gumPts.empty()) {
      std::vector<double> d(g.v.size());
      double dmin = INFINITY;
      for (size_t k = 0; k < g.v.size(); ++k) dmin = std::min(dmin, d[k] = grid.nearest(P[g.v[k]]));
      std::vector<double> touching;
      for (size_t k = 0; k < g.v.size(); ++k)
        if (d[k] < dmin + 0.75) touching.push_back(sgn * height(P[g.v[k]]));
      if (std::isfinite(dmin) && !touching.empty()) gum = median(touching);
    }
    if (!(gum == gum) || tip - gum < 1.0 || gum < root) gum = tip - 0.45 * (tip - root);
    for (uint32_t i : g.v) {
      const double h = (sgn * height(P[i]) - gum) / (tip - gum);  // 0 gum line, 1 edge
      crownH[i] = std::clamp(kGumLineCrownHeight + (1.0 - kGumLineCrownHeight) * h, 0.0, 1.0);
    }
    tipSum[size_t(g.arch)] += sgn * tip, gumSum[size_t(g.arch)] += sgn * gum, lenSum[size_t(g.arch)] += tip - gum;
    ++count[size_t(g.arch)];
  }
  for (int a = 0; a < 2; ++a) {
    out.teeth[a] = out.byComponents ? count[size_t(a)] : 0;
    if (count[size_t(a)]) {
      out.gumLine[a] = gumSum[size_t(a)] / count[size_t(a)];
      out.crownLength[a] = lenSum[size_t(a)] / count[size_t(a)];
    }
  }
  out.lowest = INFINITY, out.highest = -INFINITY;
  for (const auto& p : P) out.lowest = std::min(out.lowest, height(p)), out.highest = std::max(out.highest, height(p));
  out.occlusal = count[0] && count[1] ? 0.5 * (tipSum[0] / count[0] + tipSum[1] / count[1])
                                      : 0.5 * (out.lowest + out.highest);

  // Layout: per arch, teeth ordered across the face; the ten nearest the midline carry the cylinder.
  glm::dvec3 mid(0.0);
  for (const auto& p : P) mid += p;
  mid /= double(P.size());
  const glm::dvec3 across = glm::normalize(glm::cross(up, glm::dvec3(0, 0, 1)));  // the face looks down +z
  for (int a = 0; a < 2; ++a) {
    std::vector<const Group*> arch;
    for (const Group& g : groups)
      if (g.arch == a) arch.push_back(&g);
    std::sort(arch.begin(), arch.end(), [&](const Group* x, const Group* y) {
      return glm::dot(x->centroid - mid, across) < glm::dot(y->centroid - mid, across);
    });
    for (size_t r = 0; r < arch.size(); ++r) {
      const float x = 0.5f * float(a) + 0.5f * (float(r) + 0.5f) / float(arch.size());
      for (uint32_t i : arch[r]->v) {
        const size_t k = size_t(std::upper_bound(meshStart.begin(), meshStart.end(), size_t(i)) - meshStart.begin()) - 1;
        out.uvs[k][i - meshStart[k]] = glm::vec2(x, float(crownH[i]));
      }
    }
    std::vector<const Group*> front = arch;
    std::sort(front.begin(), front.end(), [&](const Group* x, const Group* y) {
      return std::abs(glm::dot(x->centroid - mid, across)) < std::abs(glm::dot(y->centroid - mid, across));
    });
    if (out.byComponents && front.size() > 10) front.resize(10);
    std::vector<glm::dvec3> crown;
    for (const Group* g : front)
      for (uint32_t i : g->v)
        if (crownH[i] > kGumLineCrownHeight + 0.1 && crownH[i] < 0.9) crown.push_back(P[i]);
    if (crown.size() < 6) {
      crown.clear();
      for (const Group* g : arch)
        for (uint32_t i : g->v) crown.push_back(P[i]);
    }
    // Outward is away from the arch's upright circle (through labial and lingual faces alike);
    // the spec's cylinder follows the labial/buccal faces, the crown vertices facing out of it.
    const Cylinder upright = uprightCylinder(crown, up);
    std::vector<glm::dvec3> labial;
    for (const Group* g : front)
      for (uint32_t i : g->v)
        if (crownH[i] > kGumLineCrownHeight + 0.1 && crownH[i] < 0.9 && glm::dot(N[i], upright.normalAt(P[i])) > 0.5)
          labial.push_back(P[i]);
    Cylinder c = labial.size() >= 6 ? fitCylinder(labial, up) : upright;
    // A free axis can run off along a short arch (a large, tilted cylinder): keep it near upright.
    if (labial.size() >= 6 && (std::abs(glm::dot(c.axis, up)) < std::cos(glm::radians(45.0)) || !(c.radius < 100.0)))
      c = uprightCylinder(labial, up);
    out.cylinders[a] = c;
  }
  return out;
}

}  // namespace eyetooth
