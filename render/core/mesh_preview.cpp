#include "render/core/mesh_preview.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

#include <glm/geometric.hpp>

namespace eyetooth {
namespace {

struct TriangleKey {
  uint32_t a, b, c;
  bool operator==(const TriangleKey& o) const { return a == o.a && b == o.b && c == o.c; }
};
struct TriangleHash {
  size_t operator()(const TriangleKey& k) const {
    uint64_t h = k.a * 0x9E3779B97F4A7C15ull;
    h ^= (k.b + 0x632BE59BD9B4E019ull) * 0xC2B2AE3D27D4EB4Full;
    h ^= (k.c + 0x165667B19E3779F9ull) * 0xFF51AFD7ED558CCDull;
    return size_t(h ^ (h >> 29));
  }
};

struct CellKey {
  uint64_t cell;
  uint32_t component;
  uint8_t side;
  bool operator==(const CellKey& o) const { return cell == o.cell && component == o.component && side == o.side; }
};
struct CellHash {
  size_t operator()(const CellKey& k) const {
    const uint64_t h = (k.cell ^ ((uint64_t(k.component) << 3 | k.side) * 0x9E3779B97F4A7C15ull)) * 0xFF51AFD7ED558CCDull;
    return size_t(h ^ (h >> 32));
  }
};

// What clustering must not merge, per vertex: its connected component (index connectivity: a
// tooth, a gum, the lashes are shells of their own; merging across them bridged the teeth), and
// whether it lies on an open or non-manifold edge (a part's border with the next part, a uv
// seam's split vertices): those are kept as they are, so that neighbouring parts and the two
// sides of a seam still meet without a crack.
// And which way it faces (its area-weighted normal's dominant axis and sign, 6 sides): the two
// lips, a fold's two walls, face apart, and merging them closed a subdivided head's mouth.
struct Topology {
  std::vector<uint32_t> component;
  std::vector<uint8_t> side;
  std::vector<bool> keep;
  std::vector<bool> used;  // a corner of a triangle (an unused vertex is never a representative)
};

Topology topology(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices) {
  const size_t n = positions.size();
  Topology t;
  t.used.assign(n, false);
  std::vector<glm::vec3> normal(n, glm::vec3(0.0f));
  std::vector<uint32_t> parent(n);
  for (size_t v = 0; v < n; ++v) parent[v] = uint32_t(v);
  auto find = [&](uint32_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  std::vector<uint64_t> edges;
  edges.reserve(indices.size());
  for (size_t i = 0; i + 2 < indices.size(); i += 3) {
    const uint32_t c[3] = {indices[i], indices[i + 1], indices[i + 2]};
    if (c[0] >= n || c[1] >= n || c[2] >= n) continue;
    for (uint32_t v : c) t.used[v] = true;
    const glm::vec3 f = glm::cross(positions[c[1]] - positions[c[0]], positions[c[2]] - positions[c[0]]);
    if (std::isfinite(f.x) && std::isfinite(f.y) && std::isfinite(f.z))
      for (uint32_t v : c) normal[v] += f;
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = c[k], b = c[(k + 1) % 3];
      const uint32_t ra = find(a), rb = find(b);
      if (ra != rb) parent[ra] = rb;
      edges.push_back(uint64_t(std::min(a, b)) << 32 | std::max(a, b));
    }
  }
  t.component.resize(n);
  t.side.resize(n);
  for (size_t v = 0; v < n; ++v) {
    t.component[v] = find(uint32_t(v));
    const glm::vec3 a = glm::abs(normal[v]);
    const int axis = a.x >= a.y && a.x >= a.z ? 0 : a.y >= a.z ? 1 : 2;
    t.side[v] = uint8_t(2 * axis + (normal[v][axis] < 0.0f ? 1 : 0));
  }
  std::sort(edges.begin(), edges.end());
  t.keep.assign(n, false);
  for (size_t i = 0; i < edges.size();) {
    size_t j = i + 1;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i != 2) {  // open (1) or non-manifold (3+)
      t.keep[size_t(edges[i] >> 32)] = true;
      t.keep[size_t(edges[i] & 0xFFFFFFFFu)] = true;
    }
    i = j;
  }
  return t;
}

// One clustering at cell size `cell` (scene units): the triangles that survive.
std::vector<uint32_t> cluster(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices,
                              const Topology& topo, const glm::vec3& lo, float cell) {
  const size_t n = positions.size();
  // Each vertex's cluster, numbered densely in first-seen order: a kept vertex alone, the others
  // by their cell within their component and side.
  std::unordered_map<CellKey, uint32_t, CellHash> cellOf;
  cellOf.reserve(n / 4 + 16);
  std::vector<uint32_t> vertexCell(n);
  uint32_t clusters = 0;
  for (size_t v = 0; v < n; ++v) {
    if (!topo.used[v]) {
      vertexCell[v] = UINT32_MAX;  // no triangle reads it
      continue;
    }
    const glm::vec3 p = positions[v];
    if (topo.keep[v] || !std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      vertexCell[v] = clusters++;
      continue;
    }
    const glm::vec3 q = (positions[v] - lo) / cell;
    const uint64_t x = uint64_t(std::clamp(q.x, 0.0f, 2097151.0f)), y = uint64_t(std::clamp(q.y, 0.0f, 2097151.0f)),
                   z = uint64_t(std::clamp(q.z, 0.0f, 2097151.0f));
    const auto [it, added] = cellOf.try_emplace({x | (y << 21) | (z << 42), topo.component[v], topo.side[v]}, clusters);
    if (added) ++clusters;
    vertexCell[v] = it->second;
  }
  // The representative: the vertex nearest its cell's mean position.
  std::vector<glm::dvec3> mean(clusters, glm::dvec3(0.0));
  std::vector<uint32_t> count(clusters, 0);
  for (size_t v = 0; v < n; ++v) {
    if (vertexCell[v] == UINT32_MAX) continue;
    mean[vertexCell[v]] += glm::dvec3(positions[v]);
    ++count[vertexCell[v]];
  }
  for (size_t c = 0; c < mean.size(); ++c) mean[c] /= double(count[c]);
  std::vector<uint32_t> rep(clusters, UINT32_MAX);
  std::vector<double> best(clusters, 0.0);
  for (size_t v = 0; v < n; ++v) {
    const uint32_t c = vertexCell[v];
    if (c == UINT32_MAX) continue;
    const glm::dvec3 d = glm::dvec3(positions[v]) - mean[c];
    const double d2 = glm::dot(d, d);
    if (rep[c] == UINT32_MAX || d2 < best[c]) {
      rep[c] = uint32_t(v);
      best[c] = d2;
    }
  }
  std::vector<uint32_t> out;
  std::unordered_set<TriangleKey, TriangleHash> seen;
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    const uint32_t i0 = indices[t], i1 = indices[t + 1], i2 = indices[t + 2];
    if (i0 >= n || i1 >= n || i2 >= n) continue;
    const uint32_t c0 = vertexCell[i0], c1 = vertexCell[i1], c2 = vertexCell[i2];
    if (c0 == c1 || c1 == c2 || c0 == c2) continue;  // collapsed
    uint32_t a = rep[c0], b = rep[c1], c = rep[c2];
    // A triangle that turned over (a corner's representative across a kept border from it) is
    // dropped: a small hole rather than a face shown from behind.
    const glm::vec3 before = glm::cross(positions[i1] - positions[i0], positions[i2] - positions[i0]);
    const glm::vec3 after = glm::cross(positions[b] - positions[a], positions[c] - positions[a]);
    if (!(glm::dot(before, after) > 0.0f)) continue;
    if (glm::length(after) < 1e-6f * cell * cell) continue;  // no area left (a pole's fan of kept vertices)
    // The same triangle, whichever corner comes first (orientation kept): its smallest first.
    if (b < a && b < c) {
      std::swap(a, b);  // (b, c, a)
      std::swap(b, c);
    } else if (c < a && c < b) {
      std::swap(a, c);  // (c, a, b)
      std::swap(b, c);
    }
    if (!seen.insert({a, b, c}).second) continue;
    out.insert(out.end(), {a, b, c});
  }
  return out;
}

}  // namespace

std::vector<uint32_t> previewTriangles(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices,
                                       size_t targetTriangles) {
  const size_t triangles = indices.size() / 3;
  if (triangles <= targetTriangles || targetTriangles == 0 || positions.empty()) return {};
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (uint32_t i : indices) {  // the triangles' corners only
    if (i >= positions.size()) continue;
    const glm::vec3 p = positions[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  if (!(hi.x >= lo.x && hi.y >= lo.y && hi.z >= lo.z)) return {};
  // The first cell size from the surface's area: a cluster's triangles are about twice its
  // cells, and a surface through a grid of cell c occupies ~1.5 A / c² cells.
  double area = 0.0;
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    if (indices[t] >= positions.size() || indices[t + 1] >= positions.size() || indices[t + 2] >= positions.size())
      continue;
    const glm::vec3 a = positions[indices[t]], b = positions[indices[t + 1]], c = positions[indices[t + 2]];
    const double ar = 0.5 * double(glm::length(glm::cross(b - a, c - a)));
    if (std::isfinite(ar)) area += ar;
  }
  const float extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z, 1e-20f});
  float cell = float(std::sqrt(1.5 * area / (0.5 * double(targetTriangles))));
  // More than 2^21 cells across the extent would overflow the key: never that fine.
  auto bounded = [extent](float c) { return std::clamp(std::isfinite(c) ? c : extent / 64.0f, extent / 1.0e6f, extent); };
  cell = bounded(cell);
  const Topology topo = topology(positions, indices);
  std::vector<uint32_t> out;
  for (int attempt = 0; attempt < 4; ++attempt) {
    out = cluster(positions, indices, topo, lo, cell);
    const double got = double(out.size() / 3), want = double(targetTriangles);
    if (got <= 1.5 * want && (got >= want / 1.5 || got == 0.0)) break;
    if (got == 0.0) break;
    cell = bounded(cell * float(std::sqrt(got / want)));  // triangles go as 1 / cell²
  }
  if (out.size() / 3 >= triangles) return {};  // nothing gained
  return out;
}

}  // namespace eyetooth
