#include "render/core/part_geometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>

#include "render/core/scene_parts.h"

namespace eyetooth {

namespace {

// Union-find over vertex indices.
struct Islands {
  std::vector<uint32_t> parent;
  explicit Islands(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  uint32_t find(uint32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void join(uint32_t a, uint32_t b) { parent[find(a)] = find(b); }
};

// Vertex -> welded vertex (the first vertex at the same position, to 1e-4 units).
std::vector<uint32_t> weldByPosition(const MeshData& m) {
  std::map<std::array<long long, 3>, uint32_t> seen;
  std::vector<uint32_t> w(m.positions.size());
  for (size_t i = 0; i < m.positions.size(); ++i) {
    const glm::vec3 p = m.positions[i] * 1e4f;
    const std::array<long long, 3> k{std::llround(p.x), std::llround(p.y), std::llround(p.z)};
    w[i] = seen.emplace(k, uint32_t(i)).first->second;
  }
  return w;
}

float segmentDistance(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b) {
  const glm::vec3 ab = b - a;
  const float t = glm::clamp(glm::dot(p - a, ab) / std::max(glm::dot(ab, ab), 1e-12f), 0.0f, 1.0f);
  return glm::length(p - (a + t * ab));
}

}  // namespace

OcclusionRim occlusionRim(const MeshData& m) {
  OcclusionRim rim;
  const std::vector<uint32_t> w = weldByPosition(m);
  // Edges used by exactly one triangle (undirected, welded).
  std::map<std::pair<uint32_t, uint32_t>, int> uses;
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3)
    for (int e = 0; e < 3; ++e) {
      uint32_t a = w[m.indices[t + e]], b = w[m.indices[t + (e + 1) % 3]];
      if (a == b) continue;
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  std::multimap<uint32_t, uint32_t> next;
  for (const auto& [e, n] : uses)
    if (n == 1) next.emplace(e.first, e.second), next.emplace(e.second, e.first);
  // Chain them into loops.
  std::vector<std::vector<glm::vec3>> loops;
  while (!next.empty()) {
    const uint32_t start = next.begin()->first;
    std::vector<glm::vec3> loop{m.positions[start]};
    uint32_t cur = start;
    for (;;) {
      auto it = next.find(cur);
      if (it == next.end()) break;
      const uint32_t to = it->second;
      next.erase(it);
      for (auto back = next.equal_range(to); back.first != back.second; ++back.first)
        if (back.first->second == cur) {
          next.erase(back.first);
          break;
        }
      cur = to;
      if (cur == start) break;
      loop.push_back(m.positions[cur]);
    }
    if (loop.size() >= 3) loops.push_back(std::move(loop));
  }
  // Largest loops first, at most ET_RIM_MAX_LOOPS, each resampled to its share of the points.
  std::sort(loops.begin(), loops.end(), [](const auto& a, const auto& b) { return a.size() > b.size(); });
  if (loops.size() > ET_RIM_MAX_LOOPS) loops.resize(ET_RIM_MAX_LOOPS);
  if (loops.empty()) return rim;
  const size_t share = ET_RIM_MAX_POINTS / loops.size() - 1;  // one for the closing point
  for (size_t li = 0; li < loops.size(); ++li) {
    std::vector<glm::vec3>& loop = loops[li];
    if (loop.size() > share) {  // resample evenly by arc length
      std::vector<float> acc{0.0f};
      for (size_t i = 1; i <= loop.size(); ++i)
        acc.push_back(acc.back() + glm::length(loop[i % loop.size()] - loop[i - 1]));
      std::vector<glm::vec3> out;
      for (size_t k = 0; k < share; ++k) {
        const float s = acc.back() * float(k) / float(share);
        const size_t i = size_t(std::upper_bound(acc.begin(), acc.end(), s) - acc.begin()) - 1;
        const float f = (s - acc[i]) / std::max(acc[i + 1] - acc[i], 1e-12f);
        out.push_back(glm::mix(loop[i], loop[(i + 1) % loop.size()], f));
      }
      loop = out;
    }
    glm::vec3 c(0.0f), lo(1e30f), hi(-1e30f);
    for (const glm::vec3& p : loop) c += p, lo = glm::min(lo, p), hi = glm::max(hi, p);
    c /= float(loop.size());
    for (const glm::vec3& p : loop) rim.points.push_back(glm::vec4(p, float(li)));
    rim.points.push_back(glm::vec4(loop.front(), float(li)));
    rim.loops.push_back(glm::vec4(c, 0.0f));
    rim.loopExtent.push_back(glm::vec4(0.5f * (hi - lo), 0.0f));
  }
  // Depth of each loop: the farthest any vertex or triangle centroid of the shell gets from the rim.
  auto probe = [&](const glm::vec3& p) {
    int loop = -1;
    const float d = rimDistance(rim, p, &loop);
    if (loop >= 0) rim.loops[size_t(loop)].w = std::max(rim.loops[size_t(loop)].w, d);
  };
  for (const glm::vec3& p : m.positions) probe(p);
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3)
    probe((m.positions[m.indices[t]] + m.positions[m.indices[t + 1]] + m.positions[m.indices[t + 2]]) / 3.0f);
  for (glm::vec4& l : rim.loops) l.w = std::max(l.w, 1e-3f);
  return rim;
}

float rimDistance(const OcclusionRim& rim, const glm::vec3& p, int* loop) {
  float best = 1e30f;
  int bestLoop = -1;
  for (size_t i = 0; i + 1 < rim.points.size(); ++i) {
    if (rim.points[i].w != rim.points[i + 1].w) continue;
    const float d = segmentDistance(p, glm::vec3(rim.points[i]), glm::vec3(rim.points[i + 1]));
    if (d < best) best = d, bestLoop = int(rim.points[i].w);
  }
  if (loop) *loop = bestLoop;
  return bestLoop < 0 ? 0.0f : best;
}

float occlusionMask(const OcclusionRim& rim, const glm::vec3& p, float softness, float lowerLid) {
  int loop = -1;
  const float d = rimDistance(rim, p, &loop);
  if (loop < 0) return 0.0f;
  const glm::vec4 l = rim.loops[size_t(loop)];
  const float x = glm::clamp(d / (std::max(softness, 1e-3f) * l.w), 0.0f, 1.0f);
  const float fall = 1.0f - x * x * (3.0f - 2.0f * x);  // 1 - smoothstep(0, 1, x)
  const float up = glm::clamp((p.y - l.y) / std::max(rim.loopExtent[size_t(loop)].y, 1e-3f), -1.0f, 1.0f);
  const float lid = glm::mix(lowerLid, 1.0f, glm::smoothstep(-0.6f, 0.6f, up));
  return fall * lid;
}

std::vector<glm::vec4> lashStrandCoordinates(const MeshData& m, const glm::vec3& front) {
  const size_t n = m.positions.size();
  std::vector<glm::vec4> out(n, glm::vec4(0.0f));
  if (m.uvs.size() != n) return out;
  Islands isl(n);
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    isl.join(m.indices[t], m.indices[t + 1]);
    isl.join(m.indices[t], m.indices[t + 2]);
  }
  std::map<uint32_t, std::vector<uint32_t>> cards;
  for (uint32_t i = 0; i < n; ++i) cards[isl.find(i)].push_back(i);
  int card = 0;
  for (const auto& [root, ids] : cards) {
    // The card's affine map P = P0 + J (uv - uv0), least squares over its vertices.
    glm::dvec2 mu(0.0);
    glm::dvec3 mp(0.0);
    for (uint32_t i : ids) mu += glm::dvec2(m.uvs[i]), mp += glm::dvec3(m.positions[i]);
    mu /= double(ids.size());
    mp /= double(ids.size());
    glm::dmat2 a(0.0);
    glm::dmat2x3 b(0.0);  // sum of (p - mp) (uv - mu)^T
    glm::dvec2 lo(1e30), hi(-1e30);
    for (uint32_t i : ids) {
      const glm::dvec2 du = glm::dvec2(m.uvs[i]) - mu;
      const glm::dvec3 dp = glm::dvec3(m.positions[i]) - mp;
      a += glm::outerProduct(du, du);
      b += glm::outerProduct(dp, du);
      lo = glm::min(lo, glm::dvec2(m.uvs[i]));
      hi = glm::max(hi, glm::dvec2(m.uvs[i]));
    }
    const double det = glm::determinant(a);
    const glm::dmat2x3 j = std::abs(det) > 1e-18 ? b * glm::inverse(a) : glm::dmat2x3(1.0);
    const glm::dvec2 extent = hi - lo;
    const double lenU = glm::length(j[0]) * extent.x, lenV = glm::length(j[1]) * extent.y;
    const int strand = lenU < lenV ? 0 : 1, along = 1 - strand;  // root-to-tip axis: the shorter one
    // Root: the strand-axis end further back along `front`.
    double frontLo = 0.0, frontHi = 0.0;
    int nLo = 0, nHi = 0;
    for (uint32_t i : ids) {
      const double s = (double(m.uvs[i][strand]) - lo[strand]) / std::max(extent[strand], 1e-12);
      const double f = glm::dot(glm::dvec3(m.positions[i]), glm::dvec3(front));
      if (s < 0.25) frontLo += f, ++nLo;
      if (s > 0.75) frontHi += f, ++nHi;
    }
    const bool rootAtLo = nLo == 0 || nHi == 0 || frontLo / nLo <= frontHi / nHi;
    const double mmPerUv = glm::length(j[along]);
    // A lower-lid card: its strands run downwards more than they run out (an upper lid's
    // lashes point forwards, and curl up).
    glm::dvec3 rootP(0.0), tipP(0.0);
    for (uint32_t i : ids) {
      double s = (double(m.uvs[i][strand]) - lo[strand]) / std::max(extent[strand], 1e-12);
      if (!rootAtLo) s = 1.0 - s;
      rootP += (1.0 - s) * glm::dvec3(m.positions[i]);
      tipP += s * glm::dvec3(m.positions[i]);
    }
    const glm::dvec3 dir = tipP - rootP;
    const bool lower = dir.y < -0.5 * glm::length(dir);
    const float cardId = lower ? -float(card + 1) : float(card + 1);
    for (uint32_t i : ids) {
      const glm::dvec2 uv(m.uvs[i]);
      double t = (uv[strand] - lo[strand]) / std::max(extent[strand], 1e-12);
      if (!rootAtLo) t = 1.0 - t;
      const double s = (uv[along] - lo[along]) * mmPerUv;
      const double z = (uv[along] - lo[along]) / std::max(extent[along], 1e-12);
      out[i] = glm::vec4(float(s), float(t), float(z), cardId);
    }
    ++card;
  }
  return out;
}

std::vector<glm::vec4> tongueMask(const MeshData& m, const SceneDentition& den,
                                  const std::vector<const MeshData*>& teeth) {
  const size_t n = m.positions.size();
  std::vector<glm::vec4> out(n, glm::vec4(0.0f));
  const glm::vec3 axisP = den.cylinderPoint[1], axis = glm::normalize(den.cylinderAxis[1]);
  auto radial = [&](const glm::vec3& p) {
    const glm::vec3 d = p - axisP;
    return glm::length(d - glm::dot(d, axis) * axis);
  };
  const float occlusal = den.archY.y, upperGum = den.archY.z;
  double rSum = 0.0;
  size_t rN = 0;
  for (const MeshData* t : teeth)
    for (const glm::vec3& p : t->positions)
      if (p.y < occlusal) rSum += radial(p), ++rN;
  if (rN == 0 || upperGum <= occlusal) return out;
  const float lowerRadius = float(rSum / double(rN));
  Islands isl(n);
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    isl.join(m.indices[t], m.indices[t + 1]);
    isl.join(m.indices[t], m.indices[t + 2]);
  }
  struct Island { double area = 0.0; glm::dvec3 c{0.0}; float maxY = -1e30f; };
  std::map<uint32_t, Island> islands;
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
    Island& is = islands[isl.find(m.indices[t])];
    const double area = 0.5 * glm::length(glm::cross(b - a, c - a));
    is.area += area;
    is.c += area * glm::dvec3(a + b + c) / 3.0;
    is.maxY = std::max({is.maxY, a.y, b.y, c.y});
  }
  uint32_t best = UINT32_MAX;
  double bestArea = 0.0;
  const float reach = occlusal + 0.5f * (upperGum - occlusal);  // half-way up the upper crowns
  for (auto& [root, is] : islands) {
    if (is.area <= 0.0) continue;
    const glm::vec3 c(is.c / is.area);
    if (c.y < occlusal && radial(c) < lowerRadius && is.maxY < reach && is.area > bestArea)
      best = root, bestArea = is.area;
  }
  if (best == UINT32_MAX) return out;
  for (uint32_t i = 0; i < n; ++i)
    if (isl.find(i) == best) out[i].x = 1.0f;
  return out;
}

}  // namespace eyetooth
