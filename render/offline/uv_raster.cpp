#include "render/offline/uv_raster.h"

#include <algorithm>
#include <cmath>

namespace eyetooth {

double UvLayout::texelWorldSize() const {
  double sum = 0.0;
  size_t n = 0;
  for (size_t i = 0; i < prim.size(); ++i)
    if (prim[i] >= 0) {
      sum += area[i];
      ++n;
    }
  return n ? std::sqrt(sum / double(n)) : 0.0;
}

std::string uvLayoutProblem(const MeshData& mesh) {
  if (mesh.uvs.size() != mesh.positions.size() || mesh.uvs.empty()) return "it has no UVs (texture coordinates)";
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const glm::vec2 a = mesh.uvs[mesh.indices[t]], b = mesh.uvs[mesh.indices[t + 1]], d = mesh.uvs[mesh.indices[t + 2]];
    if (std::abs(double(b.x - a.x) * (d.y - a.y) - double(b.y - a.y) * (d.x - a.x)) > 1e-12) return "";
  }
  return "its UVs are degenerate (every UV triangle has zero area)";
}

std::string rasterizeUvLayout(const MeshData& mesh, const glm::mat4& xf, int size, UvLayout& out) {
  if (size < 1) return "bake size must be at least 1";
  if (auto e = uvLayoutProblem(mesh); !e.empty()) return e;
  const size_t nt = mesh.indices.size() / 3;
  // The tile: floor of the area-weighted UV centroid.
  glm::dvec2 c(0.0);
  double uvArea = 0.0;
  for (size_t t = 0; t < nt; ++t) {
    const glm::vec2 a = mesh.uvs[mesh.indices[3 * t]], b = mesh.uvs[mesh.indices[3 * t + 1]],
                    d = mesh.uvs[mesh.indices[3 * t + 2]];
    const double ar = 0.5 * std::abs(double(b.x - a.x) * (d.y - a.y) - double(b.y - a.y) * (d.x - a.x));
    c += ar * glm::dvec2(a + b + d) / 3.0;
    uvArea += ar;
  }
  if (!(uvArea > 1e-12)) return "its UVs are degenerate (every UV triangle has zero area)";
  c /= uvArea;
  out = UvLayout{};
  out.size = size;
  out.tile = glm::vec2(std::floor(c.x), std::floor(c.y));
  const size_t n = size_t(size) * size_t(size);
  out.prim.assign(n, -1);
  out.position.assign(n, glm::vec3(0.0f));
  out.normal.assign(n, glm::vec3(0, 0, 1));
  out.tangent.assign(n, glm::vec3(1, 0, 0));
  out.geometricNormal.assign(n, glm::vec3(0, 0, 1));
  out.bitangentSign.assign(n, 1.0f);
  out.area.assign(n, 0.0f);

  const glm::mat3 nm = glm::transpose(glm::inverse(glm::mat3(xf)));
  const bool haveTangents = mesh.tangents.size() == mesh.positions.size();
  glm::dvec2 lenSum(0.0);
  double lenWeight = 0.0;
  std::vector<char> claimed(n, 0);
  for (size_t t = 0; t < nt; ++t) {
    const uint32_t i0 = mesh.indices[3 * t], i1 = mesh.indices[3 * t + 1], i2 = mesh.indices[3 * t + 2];
    const glm::vec3 p0 = glm::vec3(xf * glm::vec4(mesh.positions[i0], 1.0f));
    const glm::vec3 p1 = glm::vec3(xf * glm::vec4(mesh.positions[i1], 1.0f));
    const glm::vec3 p2 = glm::vec3(xf * glm::vec4(mesh.positions[i2], 1.0f));
    // Texel coordinates: x = u' size, y = (1 - v') size with uv' = uv - tile.
    auto toPix = [&](uint32_t i) {
      const glm::vec2 uv = mesh.uvs[i] - out.tile;
      return glm::dvec2(double(uv.x) * size, (1.0 - double(uv.y)) * size);
    };
    const glm::dvec2 a = toPix(i0), b = toPix(i1), d = toPix(i2);
    const double area2 = (b.x - a.x) * (d.y - a.y) - (b.y - a.y) * (d.x - a.x);  // signed, pixels^2 x 2
    if (std::abs(area2) < 1e-12) continue;
    const glm::vec3 ngRaw = glm::cross(p1 - p0, p2 - p0);
    const double worldArea = 0.5 * glm::length(ngRaw);
    const float texelArea = float(worldArea / (0.5 * std::abs(area2)));  // world area per texel
    const glm::vec3 ng = glm::length(ngRaw) > 0.0f ? glm::normalize(ngRaw) : glm::vec3(0, 0, 1);
    // World length per unit u and v (from the triangle's Jacobian), averaged by UV area.
    {
      const glm::dvec2 du1 = glm::dvec2(mesh.uvs[i1] - mesh.uvs[i0]), du2 = glm::dvec2(mesh.uvs[i2] - mesh.uvs[i0]);
      const double det = du1.x * du2.y - du1.y * du2.x;
      if (std::abs(det) > 1e-14) {
        const glm::dvec3 e1 = glm::dvec3(p1 - p0), e2 = glm::dvec3(p2 - p0);
        const glm::dvec3 dPdu = (e1 * du2.y - e2 * du1.y) / det, dPdv = (e2 * du1.x - e1 * du2.x) / det;
        const double w = std::abs(det);
        lenSum += w * glm::dvec2(glm::length(dPdu), glm::length(dPdv));
        lenWeight += w;
      }
    }
    const int x0 = std::max(0, int(std::floor(std::min({a.x, b.x, d.x}))));
    const int x1 = std::min(size - 1, int(std::ceil(std::max({a.x, b.x, d.x}))));
    const int y0 = std::max(0, int(std::floor(std::min({a.y, b.y, d.y}))));
    const int y1 = std::min(size - 1, int(std::ceil(std::max({a.y, b.y, d.y}))));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const glm::dvec2 q(x + 0.5, y + 0.5);
        const double w0 = ((b.x - q.x) * (d.y - q.y) - (b.y - q.y) * (d.x - q.x)) / area2;
        const double w1 = ((d.x - q.x) * (a.y - q.y) - (d.y - q.y) * (a.x - q.x)) / area2;
        const double w2 = 1.0 - w0 - w1;
        constexpr double kEdge = -1e-9;  // texel centres on a shared edge go to the first triangle
        if (w0 < kEdge || w1 < kEdge || w2 < kEdge) continue;
        const size_t k = out.index(x, y);
        if (claimed[k]) {
          if (claimed[k] == 1) ++out.overlapping;
          claimed[k] = 2;
          continue;
        }
        claimed[k] = 1;
        out.prim[k] = int(t);
        const float f0 = float(w0), f1 = float(w1), f2 = float(w2);
        out.position[k] = f0 * p0 + f1 * p1 + f2 * p2;
        glm::vec3 nn = ng;
        if (mesh.normals.size() == mesh.positions.size()) {
          const glm::vec3 ni = nm * (f0 * mesh.normals[i0] + f1 * mesh.normals[i1] + f2 * mesh.normals[i2]);
          if (glm::length(ni) > 0.0f) nn = glm::normalize(ni);
        }
        out.normal[k] = nn;
        out.geometricNormal[k] = glm::dot(ng, nn) < 0.0f ? -ng : ng;
        glm::vec3 tg(0.0f);
        float sign = 1.0f;
        if (haveTangents) {
          const glm::vec4 t4 = f0 * mesh.tangents[i0] + f1 * mesh.tangents[i1] + f2 * mesh.tangents[i2];
          tg = glm::mat3(xf) * glm::vec3(t4);
          sign = mesh.tangents[i0].w < 0.0f ? -1.0f : 1.0f;
        }
        tg -= nn * glm::dot(nn, tg);
        if (glm::dot(tg, tg) < 1e-12f)  // the shader's fallback (common_hybrid_normals.glsl)
          tg = std::abs(nn.x) < 0.9f ? glm::cross(nn, glm::vec3(1, 0, 0)) : glm::cross(nn, glm::vec3(0, 1, 0));
        out.tangent[k] = glm::normalize(tg);
        out.bitangentSign[k] = sign;
        out.area[k] = texelArea;
        ++out.covered;
      }
  }
  if (lenWeight > 0.0) out.unitsPerUv = glm::vec2(lenSum / lenWeight);
  if (out.covered == 0) return "no triangle covers a texel centre of its UV tile at this size";
  return "";
}

void dilate(std::vector<float>& data, int channels, int size, std::vector<char>& filled, int gutter) {
  channels = std::min(channels, 32);
  std::vector<char> next = filled;
  std::vector<size_t> todo;
  for (int pass = 0; pass < gutter; ++pass) {
    todo.clear();
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        const size_t k = size_t(y) * size + x;
        if (filled[k]) continue;
        int count = 0;
        float acc[32] = {};
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int xx = x + dx, yy = y + dy;
            if ((dx == 0 && dy == 0) || xx < 0 || yy < 0 || xx >= size || yy >= size) continue;
            const size_t j = size_t(yy) * size + xx;
            if (!filled[j]) continue;
            for (int c = 0; c < channels; ++c) acc[c] += data[j * channels + c];
            ++count;
          }
        if (!count) continue;
        for (int c = 0; c < channels; ++c) data[k * channels + c] = acc[c] / float(count);
        next[k] = 1;
        todo.push_back(k);
      }
    if (todo.empty()) break;
    filled = next;
  }
}

}  // namespace eyetooth
