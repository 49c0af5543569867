// One part from polygons to a render-ready MeshData: subdivision, triangulation,
// welding, degenerate triangles, normals, tangents, sparse blendshape deltas.
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "render/core/mesh_import_internal.h"
#include "render/core/mesh_subdivide.h"

namespace eyetooth::meshio {

namespace {

// Output vertex ids for corners, keyed by (position index, uv, normal, tag). A chain of
// entries per position index; the heads live in a vector for large parts and in a hash
// map for parts that use few of the file's positions.
class WeldMap {
 public:
  WeldMap(size_t positionCount, size_t corners) : dense_(corners * 4 >= positionCount) {
    if (dense_)
      head_.assign(positionCount, -1);
    else
      sparse_.reserve(corners);
    entries_.reserve(corners);
  }
  // Returns the id for the key, adding `nextId` when new (then `added` is true).
  uint32_t find(uint32_t pos, int32_t uv, int32_t nrm, uint64_t tag, uint32_t nextId, bool& added) {
    int32_t& h = dense_ ? head_[pos] : sparse_.emplace(pos, -1).first->second;
    for (int32_t e = h; e >= 0; e = entries_[size_t(e)].next) {
      const Entry& x = entries_[size_t(e)];
      if (x.uv == uv && x.nrm == nrm && x.tag == tag) {
        added = false;
        return x.id;
      }
    }
    entries_.push_back({uv, nrm, tag, nextId, h});
    h = int32_t(entries_.size() - 1);
    added = true;
    return nextId;
  }

 private:
  struct Entry {
    int32_t uv, nrm;
    uint64_t tag;
    uint32_t id;
    int32_t next;
  };
  bool dense_;
  std::vector<int32_t> head_;
  std::unordered_map<uint32_t, int32_t> sparse_;
  std::vector<Entry> entries_;
};

bool degenerate(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  const glm::vec3 e0 = b - a, e1 = c - a, e2 = c - b;
  const float l2 = std::max({glm::dot(e0, e0), glm::dot(e1, e1), glm::dot(e2, e2)});
  const float area2 = glm::length(glm::cross(e0, e1));
  // Collinear to within float rounding, or all three corners in one point.
  return !(area2 > 1e-8f * l2) || !(l2 > 0.0f);
}

// Non-subdivided path: `src`/`faces` are final polygons.
void buildFlat(const PolySource& src, const PolyFaces& faces, const BuildSettings& settings, ImportedPart& part,
               size_t& degenerateCount) {
  const std::vector<glm::vec3>& P = *src.positions;
  const size_t corners = faces.cornerPos.size();
  bool fileNormals = src.normals != nullptr;
  for (size_t c = 0; c < corners && fileNormals; ++c) fileNormals = faces.cornerNormal[c] >= 0;
  const bool haveUv = src.uvs != nullptr;

  // Weld corners into vertices.
  WeldMap weld(P.size(), corners);
  std::vector<uint32_t> cornerVertex(corners);
  std::vector<uint32_t> srcPos, srcNrm;
  std::vector<uint64_t> vertexTag;
  srcPos.reserve(corners / 2);
  size_t c0 = 0;
  for (size_t f = 0; f < faces.faceSizes.size(); ++f) {
    const uint32_t n = faces.faceSizes[f];
    uint64_t tag = 0;
    if (!fileNormals)
      tag = faces.flatGroupZero && faces.faceSmooth[f] == 0 ? (uint64_t(f) + 1) << 32 : faces.faceSmooth[f];
    for (uint32_t k = 0; k < n; ++k) {
      const size_t c = c0 + k;
      const int32_t uv = haveUv ? faces.cornerUv[c] : -1;
      const int32_t nrm = fileNormals ? faces.cornerNormal[c] : -1;
      bool added = false;
      const uint32_t id = weld.find(faces.cornerPos[c], uv, nrm, tag, uint32_t(srcPos.size()), added);
      if (added) {
        srcPos.push_back(faces.cornerPos[c]);
        srcNrm.push_back(uint32_t(nrm));
        vertexTag.push_back(tag);
        part.mesh.uvs.push_back(uv >= 0 ? (*src.uvs)[size_t(uv)] : glm::vec2(0.0f));
      }
      cornerVertex[c] = id;
    }
    c0 += n;
  }

  // Triangulate (fans; quads along the shorter diagonal), dropping degenerate triangles.
  std::vector<uint32_t>& tri = part.mesh.indices;
  tri.reserve(corners * 2);
  auto emit = [&](uint32_t a, uint32_t b, uint32_t c) {
    if (degenerate(P[srcPos[a]], P[srcPos[b]], P[srcPos[c]])) {
      ++degenerateCount;
      return;
    }
    if (settings.flipWinding) std::swap(b, c);
    tri.insert(tri.end(), {a, b, c});
  };
  c0 = 0;
  for (size_t f = 0; f < faces.faceSizes.size(); ++f) {
    const uint32_t n = faces.faceSizes[f];
    const uint32_t* v = &cornerVertex[c0];
    if (n == 4) {
      const float d02 = glm::length(P[srcPos[v[2]]] - P[srcPos[v[0]]]);
      const float d13 = glm::length(P[srcPos[v[3]]] - P[srcPos[v[1]]]);
      if (d13 < d02) {
        emit(v[0], v[1], v[3]);
        emit(v[1], v[2], v[3]);
      } else {
        emit(v[0], v[1], v[2]);
        emit(v[0], v[2], v[3]);
      }
    } else {
      for (uint32_t k = 1; k + 1 < n; ++k) emit(v[0], v[k], v[k + 1]);
    }
    c0 += n;
  }

  // Drop vertices only dropped triangles used.
  std::vector<uint32_t> remap(srcPos.size(), UINT32_MAX);
  uint32_t used = 0;
  for (uint32_t& i : tri) {
    if (remap[i] == UINT32_MAX) remap[i] = used++;
    i = remap[i];
  }
  {
    std::vector<uint32_t> sp(used), sn(used);
    std::vector<uint64_t> tg(used);
    std::vector<glm::vec2> uv(used);
    for (size_t v = 0; v < remap.size(); ++v)
      if (remap[v] != UINT32_MAX) {
        sp[remap[v]] = srcPos[v];
        sn[remap[v]] = srcNrm[v];
        tg[remap[v]] = vertexTag[v];
        uv[remap[v]] = part.mesh.uvs[v];
      }
    srcPos.swap(sp);
    srcNrm.swap(sn);
    vertexTag.swap(tg);
    part.mesh.uvs.swap(uv);
  }
  MeshData& m = part.mesh;
  m.positions.resize(used);
  for (uint32_t v = 0; v < used; ++v) m.positions[v] = P[srcPos[v]];

  // Vertices that share a normal: same position index and smoothing tag (UV seams weld).
  std::vector<uint32_t> smoothKey;
  if (std::all_of(vertexTag.begin(), vertexTag.end(), [](uint64_t t) { return t == 0; })) {
    smoothKey = srcPos;
  } else {
    WeldMap keys(P.size(), used);
    smoothKey.resize(used);
    uint32_t next = 0;
    for (uint32_t v = 0; v < used; ++v) {
      bool added = false;
      smoothKey[v] = keys.find(srcPos[v], -1, -1, vertexTag[v], next, added);
      if (added) ++next;
    }
  }

  if (fileNormals) {
    m.normals.resize(used);
    bool ok = true;
    for (uint32_t v = 0; v < used; ++v) {
      const glm::vec3 n = (*src.normals)[srcNrm[v]];
      const float len = glm::length(n);
      ok = ok && len > 1e-20f;
      m.normals[v] = len > 1e-20f ? n / len : glm::vec3(0, 0, 1);
    }
    if (!ok) {
      fileNormals = false;
      computeNormals(m, smoothKey);
    }
  } else {
    computeNormals(m, smoothKey);
  }
  computeTangents(m);

  // Sparse blendshape deltas; normal deltas from the file, else the change of the computed normals.
  std::vector<glm::vec3> computedBase;
  MeshData expr;
  for (const PolySource::Target& t : src.targets) {
    const std::vector<glm::vec3>& D = *t.deltaPositions;
    std::vector<char> moved(used, 0);
    bool any = false;
    for (uint32_t v = 0; v < used; ++v) {
      const glm::vec3 d = D[srcPos[v]];
      moved[v] = settings.sparseThreshold > 0.0f ? glm::length(d) > settings.sparseThreshold : d != glm::vec3(0.0f);
      any = any || moved[v];
    }
    if (!any) continue;
    std::vector<glm::vec3> dn(used, glm::vec3(0.0f));
    if (t.deltaNormals && fileNormals) {
      for (uint32_t v = 0; v < used; ++v) dn[v] = (*t.deltaNormals)[srcNrm[v]];
    } else {
      if (computedBase.empty()) {
        if (fileNormals) {
          MeshData base;
          base.positions = m.positions;
          base.indices = m.indices;
          computeNormals(base, smoothKey);
          computedBase = std::move(base.normals);
        } else {
          computedBase = m.normals;
        }
        expr.indices = m.indices;
      }
      expr.positions = m.positions;
      for (uint32_t v = 0; v < used; ++v)
        if (moved[v]) expr.positions[v] += D[srcPos[v]];
      computeNormals(expr, smoothKey);
      for (uint32_t v = 0; v < used; ++v) dn[v] = expr.normals[v] - computedBase[v];
    }
    MorphTarget mt;
    mt.target = t.target;
    for (uint32_t v = 0; v < used; ++v) {
      if (!moved[v] && !(glm::length(dn[v]) > 1e-6f)) continue;
      mt.indices.push_back(v);
      mt.deltaPositions.push_back(moved[v] ? D[srcPos[v]] : glm::vec3(0.0f));
      mt.deltaNormals.push_back(dn[v]);
    }
    m.morphs.push_back(std::move(mt));
  }
}

}  // namespace

size_t estimateTriangles(const PolyFaces& faces, int subdivisionLevels) {
  size_t n = 0;
  if (subdivisionLevels <= 0) {
    for (uint32_t s : faces.faceSizes) n += s >= 3 ? s - 2 : 0;
    return n;
  }
  // Catmull-Clark: an n-gon becomes n quads, then each quad 4 per level; 2 triangles a quad.
  for (uint32_t s : faces.faceSizes) n += s;
  for (int l = 1; l < subdivisionLevels; ++l) n *= 4;
  return 2 * n;
}

void buildPart(const PolySource& src, const PolyFaces& faces, const BuildSettings& settings, ImportedPart& part,
               size_t& degenerateCount, std::vector<std::string>& warnings) {
  if (settings.subdivisionLevels > 0) {
    RefinedPolys refined;
    std::string why;
    if (subdividePolys(src, faces, settings.subdivisionLevels, refined, why)) {
      BuildSettings s = settings;
      s.subdivisionLevels = 0;
      degenerateCount += refined.droppedFaces;
      buildFlat(refined.source, refined.faces, s, part, degenerateCount);
      return;
    }
    warnings.push_back("part '" + part.name + "': not subdivided (" + why + ")");
  }
  buildFlat(src, faces, settings, part, degenerateCount);
}

}  // namespace eyetooth::meshio
