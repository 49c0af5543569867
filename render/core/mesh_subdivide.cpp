#include "render/core/mesh_subdivide.h"

#include <opensubdiv/far/error.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <algorithm>
#include <memory>
#include <unordered_map>

namespace eyetooth::meshio {

namespace {

using namespace OpenSubdiv;

thread_local std::string tOsdMessage;

void osdError(Far::ErrorType, const char* message) {
  if (tOsdMessage.empty()) tOsdMessage = message ? message : "unknown error";
}
void osdWarning(const char*) {}

// A row of `width` floats: the primvar interface PrimvarRefiner expects (Clear, AddWithWeight).
struct Row {
  float* p;
  int width;
  void Clear() { std::fill(p, p + width, 0.0f); }
  void AddWithWeight(const Row& s, float w) {
    for (int i = 0; i < width; ++i) p[i] += w * s.p[i];
  }
};
struct Rows {
  float* base;
  int width;
  Row operator[](int i) const { return {base + size_t(i) * size_t(width), width}; }
};

}  // namespace

bool subdividePolys(const PolySource& src, const PolyFaces& faces, int levels, RefinedPolys& out, std::string& why) {
  levels = std::clamp(levels, 1, 3);
  // Local vertices and UV values, faces without repeated consecutive corners.
  std::unordered_map<uint32_t, int> localPos, localUv;
  std::vector<uint32_t> posOfLocal;
  std::vector<glm::vec2> uvValues;
  std::vector<int> faceSizes, faceVerts, faceUvs;
  faceSizes.reserve(faces.faceSizes.size());
  faceVerts.reserve(faces.cornerPos.size());
  faceUvs.reserve(faces.cornerPos.size());
  size_t c0 = 0;
  std::vector<size_t> corners;
  for (uint32_t n : faces.faceSizes) {
    corners.clear();
    for (uint32_t k = 0; k < n; ++k) {
      const size_t c = c0 + k;
      if (!corners.empty() && faces.cornerPos[corners.back()] == faces.cornerPos[c]) continue;
      corners.push_back(c);
    }
    while (corners.size() > 1 && faces.cornerPos[corners.front()] == faces.cornerPos[corners.back()])
      corners.pop_back();
    c0 += n;
    if (corners.size() < 3) {
      ++out.droppedFaces;
      continue;
    }
    faceSizes.push_back(int(corners.size()));
    for (size_t c : corners) {
      const uint32_t p = faces.cornerPos[c];
      auto [it, added] = localPos.emplace(p, int(posOfLocal.size()));
      if (added) posOfLocal.push_back(p);
      faceVerts.push_back(it->second);
      const int32_t uv = src.uvs ? faces.cornerUv[c] : -1;
      auto [ut, uvAdded] = localUv.emplace(uint32_t(uv), int(uvValues.size()));
      if (uvAdded) uvValues.push_back(uv >= 0 ? (*src.uvs)[size_t(uv)] : glm::vec2(0.0f));
      faceUvs.push_back(ut->second);
    }
  }
  if (faceSizes.empty()) {
    why = "no faces";
    return false;
  }

  // Vertex primvars: position, then the deltas of each blendshape that moves this part.
  std::vector<size_t> targets;
  for (size_t t = 0; t < src.targets.size(); ++t) {
    const auto& D = *src.targets[t].deltaPositions;
    if (std::any_of(posOfLocal.begin(), posOfLocal.end(), [&](uint32_t p) { return D[p] != glm::vec3(0.0f); }))
      targets.push_back(t);
  }
  const int width = 3 + 3 * int(targets.size());

  Far::TopologyDescriptor desc;
  desc.numVertices = int(posOfLocal.size());
  desc.numFaces = int(faceSizes.size());
  desc.numVertsPerFace = faceSizes.data();
  desc.vertIndicesPerFace = faceVerts.data();
  Far::TopologyDescriptor::FVarChannel uvChannel;
  uvChannel.numValues = int(uvValues.size());
  uvChannel.valueIndices = faceUvs.data();
  desc.numFVarChannels = 1;
  desc.fvarChannels = &uvChannel;

  Sdc::Options sdc;
  sdc.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_ONLY);
  sdc.SetFVarLinearInterpolation(Sdc::Options::FVAR_LINEAR_CORNERS_ONLY);
  using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
  Far::SetErrorCallback(osdError);
  Far::SetWarningCallback(osdWarning);
  tOsdMessage.clear();
  std::unique_ptr<Far::TopologyRefiner> refiner(Factory::Create(desc, Factory::Options(Sdc::SCHEME_CATMARK, sdc)));
  if (!refiner) {
    why = tOsdMessage.empty() ? "OpenSubdiv refused the topology" : "OpenSubdiv: " + tOsdMessage;
    return false;
  }
  refiner->RefineUniform(Far::TopologyRefiner::UniformOptions(levels));

  const int totalVerts = refiner->GetNumVerticesTotal();
  std::vector<float> vdata(size_t(totalVerts) * width, 0.0f);
  for (size_t v = 0; v < posOfLocal.size(); ++v) {
    float* row = &vdata[v * width];
    const glm::vec3 p = (*src.positions)[posOfLocal[v]];
    row[0] = p.x, row[1] = p.y, row[2] = p.z;
    for (size_t k = 0; k < targets.size(); ++k) {
      const glm::vec3 d = (*src.targets[targets[k]].deltaPositions)[posOfLocal[v]];
      row[3 + 3 * k] = d.x, row[4 + 3 * k] = d.y, row[5 + 3 * k] = d.z;
    }
  }
  const int totalUvs = refiner->GetNumFVarValuesTotal(0);
  std::vector<float> uvdata(size_t(totalUvs) * 2, 0.0f);
  for (size_t i = 0; i < uvValues.size(); ++i) uvdata[2 * i] = uvValues[i].x, uvdata[2 * i + 1] = uvValues[i].y;

  Far::PrimvarRefiner primvar(*refiner);
  Rows vsrc{vdata.data(), width}, usrc{uvdata.data(), 2};
  for (int l = 1; l <= levels; ++l) {
    Rows vdst{vsrc.base + size_t(refiner->GetLevel(l - 1).GetNumVertices()) * width, width};
    Rows udst{usrc.base + size_t(refiner->GetLevel(l - 1).GetNumFVarValues(0)) * 2, 2};
    primvar.Interpolate(l, vsrc, vdst);
    primvar.InterpolateFaceVarying(l, usrc, udst, 0);
    vsrc = vdst;
    usrc = udst;
  }

  const Far::TopologyLevel& last = refiner->GetLevel(levels);
  const int nv = last.GetNumVertices(), nuv = last.GetNumFVarValues(0), nf = last.GetNumFaces();
  out.positions.resize(size_t(nv));
  out.deltas.assign(targets.size(), std::vector<glm::vec3>(size_t(nv)));
  for (int v = 0; v < nv; ++v) {
    const float* row = vsrc.base + size_t(v) * width;
    out.positions[size_t(v)] = {row[0], row[1], row[2]};
    for (size_t k = 0; k < targets.size(); ++k)
      out.deltas[k][size_t(v)] = {row[3 + 3 * k], row[4 + 3 * k], row[5 + 3 * k]};
  }
  out.uvs.resize(size_t(nuv));
  for (int i = 0; i < nuv; ++i) out.uvs[size_t(i)] = {usrc.base[2 * i], usrc.base[2 * i + 1]};
  for (int f = 0; f < nf; ++f) {
    const Far::ConstIndexArray fv = last.GetFaceVertices(f);
    const Far::ConstIndexArray fu = last.GetFaceFVarValues(f, 0);
    out.faces.faceSizes.push_back(uint32_t(fv.size()));
    for (int k = 0; k < fv.size(); ++k) {
      out.faces.cornerPos.push_back(uint32_t(fv[k]));
      out.faces.cornerUv.push_back(int32_t(fu[k]));
      out.faces.cornerNormal.push_back(-1);
    }
    out.faces.faceSmooth.push_back(1);
  }
  out.source.positions = &out.positions;
  out.source.uvs = src.uvs ? &out.uvs : nullptr;
  out.source.normals = nullptr;
  for (size_t k = 0; k < targets.size(); ++k)
    out.source.targets.push_back({src.targets[targets[k]].target, &out.deltas[k], nullptr});
  return true;
}

}  // namespace eyetooth::meshio
