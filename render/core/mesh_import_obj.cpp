// Wavefront OBJ + MTL (and .obj.xz) through tinyobjloader, and blendshape folders
// of same-topology OBJs. Parts: one per object/group and material.
#include <tiny_obj_loader.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <istream>
#include <map>
#include <streambuf>

#include "render/core/mesh_import_internal.h"

namespace fs = std::filesystem;

namespace eyetooth::meshio {

namespace {

// Reads bytes in place (tinyobj parses from an istream; nothing is ever written back).
struct MemoryBuf : std::streambuf {
  explicit MemoryBuf(std::string_view s) {
    char* p = const_cast<char*>(s.data());
    setg(p, p, p + s.size());
  }
};

std::string firstLine(const std::string& s) {
  std::string l = s.substr(0, s.find('\n'));
  while (!l.empty() && (l.back() == '\r' || l.back() == ' ')) l.pop_back();
  return l;
}

// The OBJ text of a .obj or .obj.xz file (by content: xz data is decompressed).
MeshBytes readObjText(const std::string& path) {
  MeshBytes bytes = MeshBytes::read(path);
  if (isXz(bytes.view())) {
    bytes = MeshBytes(decompressXz(path, bytes.view()));
  } else if (endsWithNoCase(path, ".xz")) {
    fail(path, "not valid xz data (no xz header)");
  }
  const std::string_view t = bytes.view();
  if (std::memchr(t.data(), '\0', std::min<size_t>(t.size(), 4096)) != nullptr)
    fail(path, "not an OBJ file (binary data)");
  return bytes;
}

struct ObjFile {
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warnings;
};

ObjFile parseObj(const std::string& path, std::string_view text, bool withMaterials) {
  ObjFile obj;
  MemoryBuf buf(text);
  std::istream in(&buf);
  std::string dir = fs::path(path).parent_path().string();
  if (dir.empty()) dir = ".";
  tinyobj::MaterialFileReader materials(dir);
  std::string err;
  const bool ok = tinyobj::LoadObj(&obj.attrib, &obj.shapes, &obj.materials, &obj.warnings, &err, &in,
                                   withMaterials ? &materials : nullptr, /*triangulate=*/false,
                                   /*default_vcols_fallback=*/false);
  if (!ok) fail(path, "not a valid OBJ file: " + firstLine(err.empty() ? obj.warnings : err));
  return obj;
}

void checkFinite(const std::string& path, const std::vector<tinyobj::real_t>& v, int width, const char* what) {
  for (size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      fail(path, std::string(what) + " " + std::to_string(i / width + 1) + " is not a finite number (NaN or inf)");
}

// What a line scan shows that tinyobj does not: whether `s` statements are present
// (then smoothing group 0 means flat), and groups with no faces.
struct ObjScan {
  bool smoothingStatements = false;
  std::vector<std::string> emptyGroups;
  std::string nonFinite;  // e.g. "vertex 3" when a v/vn/vt line spells nan or inf (tinyobj reads 0)
};

ObjScan scanObj(std::string_view t) {
  ObjScan scan;
  std::string group;
  bool groupOpen = false, groupHasFaces = false;
  size_t counts[3] = {0, 0, 0};  // v, vn, vt lines so far
  auto closeGroup = [&] {
    if (groupOpen && !groupHasFaces && group != "default") scan.emptyGroups.push_back(group);
  };
  for (size_t i = 0; i < t.size();) {
    size_t end = t.find('\n', i);
    if (end == std::string::npos) end = t.size();
    size_t a = i;
    while (a < end && (t[a] == ' ' || t[a] == '\t')) ++a;
    if (a + 2 < end && t[a] == 'v') {
      const char k = t[a + 1];
      const int kind = k == ' ' || k == '\t' ? 0 : k == 'n' ? 1 : k == 't' ? 2 : -1;
      if (kind >= 0) {
        ++counts[kind];
        if (scan.nonFinite.empty())
          for (size_t b = a + 2; b < end; ++b)
            if (t[b] == 'n' || t[b] == 'N' || t[b] == 'i' || t[b] == 'I') {
              static const char* kNames[] = {"vertex", "normal", "texture coordinate"};
              scan.nonFinite = std::string(kNames[kind]) + " " + std::to_string(counts[kind]);
              break;
            }
      }
    }
    if (a + 1 < end && (t[a + 1] == ' ' || t[a + 1] == '\t')) {
      const char c = t[a];
      if (c == 's') scan.smoothingStatements = true;
      if (c == 'f') groupHasFaces = true;
      if (c == 'g' || c == 'o') {
        closeGroup();
        size_t b = a + 2, e = end;
        while (b < e && (t[b] == ' ' || t[b] == '\t')) ++b;
        while (e > b && (t[e - 1] == '\r' || t[e - 1] == ' ' || t[e - 1] == '\t')) --e;
        group = std::string(t.substr(b, e - b));
        groupOpen = true;
        groupHasFaces = false;
      }
    }
    i = end + 1;
  }
  closeGroup();
  return scan;
}

std::string resolveTexture(const std::string& dir, std::string name) {
  if (name.empty()) return "";
  std::replace(name.begin(), name.end(), '\\', '/');
  fs::path p(name);
  if (p.is_relative()) p = fs::path(dir) / p;
  std::error_code ec;
  fs::path abs = fs::absolute(p, ec);
  return (ec ? p : abs).lexically_normal().string();
}

struct Blendshapes {
  std::vector<std::string> names;
  std::vector<std::vector<glm::vec3>> deltas;  // file units, per base vertex
};

Blendshapes loadBlendshapes(const std::string& basePath, const std::string& dir,
                            const std::vector<tinyobj::real_t>& base) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) fail(dir, "blendshape folder not found");
  if (!fs::is_directory(dir, ec)) fail(dir, "is not a folder (expected a folder of blendshape OBJs)");
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (!e.is_regular_file(ec) || !(endsWithNoCase(n, ".obj") || endsWithNoCase(n, ".obj.xz"))) continue;
    if (fs::equivalent(e.path(), basePath, ec)) continue;
    files.push_back(e.path());
  }
  if (ec) fail(dir, "cannot list the blendshape folder: " + ec.message());
  if (files.empty()) fail(dir, "no .obj or .obj.xz files in the blendshape folder");
  std::sort(files.begin(), files.end());
  Blendshapes b;
  const size_t nv = base.size() / 3;
  for (const fs::path& f : files) {
    const std::string p = f.string();
    const MeshBytes text = readObjText(p);
    if (const ObjScan scan = scanObj(text.view()); !scan.nonFinite.empty())
      fail(p, scan.nonFinite + " is not a finite number (NaN or inf)");
    const ObjFile obj = parseObj(p, text.view(), false);
    const size_t n = obj.attrib.vertices.size() / 3;
    if (n != nv)
      fail(p, "blendshape has " + std::to_string(n) + " vertices, but the base mesh '" + basePath + "' has " +
                  std::to_string(nv));
    checkFinite(p, obj.attrib.vertices, 3, "vertex");
    std::string name = f.filename().string();
    name = name.substr(0, name.size() - (endsWithNoCase(name, ".obj.xz") ? 7 : 4));
    std::vector<glm::vec3> d(nv);
    for (size_t i = 0; i < nv; ++i)
      d[i] = {float(obj.attrib.vertices[3 * i] - base[3 * i]), float(obj.attrib.vertices[3 * i + 1] - base[3 * i + 1]),
              float(obj.attrib.vertices[3 * i + 2] - base[3 * i + 2])};
    b.names.push_back(name);
    b.deltas.push_back(std::move(d));
  }
  return b;
}

}  // namespace

ImportedAsset importObj(const std::string& path, const MeshImportOptions& options) {
  ObjFile obj;
  ObjScan scan;
  {
    const MeshBytes text = readObjText(path);
    obj = parseObj(path, text.view(), true);
    scan = scanObj(text.view());
  }
  if (!scan.nonFinite.empty()) fail(path, scan.nonFinite + " is not a finite number (NaN or inf)");
  ImportedAsset asset;
  asset.path = path;
  for (size_t a = 0, b; a < obj.warnings.size(); a = b + 1) {
    b = obj.warnings.find('\n', a);
    if (b == std::string::npos) b = obj.warnings.size();
    const std::string w = firstLine(obj.warnings.substr(a, b - a));
    if (!w.empty()) asset.warnings.push_back("'" + path + "': " + w);
  }
  for (const std::string& g : scan.emptyGroups)
    asset.warnings.push_back("'" + path + "': group '" + g + "' has no faces; dropped");

  const tinyobj::attrib_t& at = obj.attrib;
  checkFinite(path, at.vertices, 3, "vertex");
  checkFinite(path, at.normals, 3, "normal");
  checkFinite(path, at.texcoords, 2, "texture coordinate");
  const int nv = int(at.vertices.size() / 3), nn = int(at.normals.size() / 3), nt = int(at.texcoords.size() / 2);

  // Units from the bounding box in file units.
  glm::dvec3 lo(1e300), hi(-1e300);
  for (int i = 0; i < nv; ++i) {
    const glm::dvec3 p(at.vertices[3 * i], at.vertices[3 * i + 1], at.vertices[3 * i + 2]);
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  asset.extentInFileUnits = nv ? std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z}) : 0.0;
  asset.units = options.units == MeshUnits::Auto ? guessUnits(asset.extentInFileUnits) : options.units;
  asset.unitsGuessed = options.units == MeshUnits::Auto;
  const float mm = float(millimetresPer(asset.units));

  // Materials (textures resolved against the OBJ's folder, where tinyobj finds the MTL).
  std::string dir = fs::path(path).parent_path().string();
  if (dir.empty()) dir = ".";
  for (const tinyobj::material_t& m : obj.materials) {
    ImportedMaterial im;
    im.name = m.name;
    im.baseColor = {float(m.diffuse[0]), float(m.diffuse[1]), float(m.diffuse[2])};
    im.baseColorTexture.path = resolveTexture(dir, m.diffuse_texname);
    im.normalTexture.path = resolveTexture(dir, m.normal_texname.empty() ? m.bump_texname : m.normal_texname);
    im.specularTexture.path = resolveTexture(dir, m.specular_texname);
    for (const TextureRef* t : {&im.baseColorTexture, &im.normalTexture, &im.specularTexture}) {
      std::error_code ec;
      if (!t->path.empty() && !fs::is_regular_file(t->path, ec))
        asset.warnings.push_back("'" + path + "': material '" + im.name + "': texture '" + t->path +
                                 "' not found; using a checker");
    }
    asset.materials.push_back(std::move(im));
  }

  // Split every shape by material; check indices on the way.
  struct Group {
    size_t shape;
    int material;
    PolyFaces faces;
    size_t sourceFaces = 0;
  };
  std::vector<Group> groups;
  size_t degenerate = 0, faceCount = 0;
  for (size_t s = 0; s < obj.shapes.size(); ++s) {
    const tinyobj::mesh_t& m = obj.shapes[s].mesh;
    size_t corners = 0;
    for (unsigned char n : m.num_face_vertices) corners += n;
    if (corners != m.indices.size() || m.material_ids.size() != m.num_face_vertices.size())
      fail(path, "shape '" + obj.shapes[s].name + "': inconsistent faces (a face with more than 255 corners?)");
    std::map<int, size_t> groupOf;
    size_t c0 = 0;
    for (size_t f = 0; f < m.num_face_vertices.size(); ++f) {
      const unsigned n = m.num_face_vertices[f];
      ++faceCount;
      for (unsigned k = 0; k < n; ++k) {
        const tinyobj::index_t& ix = m.indices[c0 + k];
        auto bad = [&](const char* what, int index, int count) {
          fail(path, "face " + std::to_string(faceCount) + " refers to " + what + " " + std::to_string(index + 1) +
                         ", but the file has " + std::to_string(count));
        };
        if (ix.vertex_index < 0 || ix.vertex_index >= nv) bad("vertex", ix.vertex_index, nv);
        if (ix.texcoord_index >= nt || ix.texcoord_index < -1) bad("texture coordinate", ix.texcoord_index, nt);
        if (ix.normal_index >= nn || ix.normal_index < -1) bad("normal", ix.normal_index, nn);
      }
      int mat = m.material_ids[f];
      if (mat < -1 || mat >= int(obj.materials.size())) mat = -1;
      if (n < 3) {
        ++degenerate;
        c0 += n;
        continue;
      }
      auto it = groupOf.find(mat);
      if (it == groupOf.end()) {
        it = groupOf.emplace(mat, groups.size()).first;
        groups.push_back({s, mat, {}});
      }
      Group& g = groups[it->second];
      g.faces.faceSizes.push_back(n);
      for (unsigned k = 0; k < n; ++k) {
        const tinyobj::index_t& ix = m.indices[c0 + k];
        g.faces.cornerPos.push_back(uint32_t(ix.vertex_index));
        g.faces.cornerUv.push_back(ix.texcoord_index);
        g.faces.cornerNormal.push_back(ix.normal_index);
      }
      g.faces.faceSmooth.push_back(f < m.smoothing_group_ids.size() ? m.smoothing_group_ids[f] : 0);
      ++g.sourceFaces;
      c0 += n;
    }
  }
  if (faceCount == 0) fail(path, "no faces (not an OBJ mesh?)");

  size_t estimate = 0;
  for (const Group& g : groups) estimate += estimateTriangles(g.faces, options.subdivisionLevels);
  if (estimate > options.maxTriangles)
    fail(path, std::to_string(estimate) + " triangles" + (options.subdivisionLevels ? " after subdivision" : "") +
                   ", more than the limit of " + std::to_string(options.maxTriangles));

  // Attributes in millimetres, and the blendshapes' deltas.
  std::vector<glm::vec3> P(static_cast<size_t>(nv)), N(static_cast<size_t>(nn));
  std::vector<glm::vec2> T(static_cast<size_t>(nt));
  for (int i = 0; i < nv; ++i)
    P[i] = mm * glm::vec3(at.vertices[3 * i], at.vertices[3 * i + 1], at.vertices[3 * i + 2]);
  for (int i = 0; i < nn; ++i) N[i] = glm::vec3(at.normals[3 * i], at.normals[3 * i + 1], at.normals[3 * i + 2]);
  for (int i = 0; i < nt; ++i) T[i] = glm::vec2(at.texcoords[2 * i], at.texcoords[2 * i + 1]);
  PolySource src;
  src.positions = &P;
  src.uvs = nt ? &T : nullptr;
  src.normals = nn ? &N : nullptr;
  Blendshapes shapes;
  if (!options.blendshapeDir.empty()) {
    shapes = loadBlendshapes(path, options.blendshapeDir, at.vertices);
    asset.morphNames = shapes.names;
    for (size_t t = 0; t < shapes.deltas.size(); ++t) {
      for (glm::vec3& d : shapes.deltas[t]) d *= mm;
      src.targets.push_back({int(t), &shapes.deltas[t], nullptr});
    }
  }
  obj.attrib = {};

  // Names: the material's, or "shape/material" when a material appears in several shapes.
  std::map<int, std::vector<size_t>> shapesOfMaterial;
  for (const Group& g : groups) shapesOfMaterial[g.material].push_back(g.shape);
  const std::string stem = fs::path(path).filename().string();
  BuildSettings settings;
  settings.subdivisionLevels = options.subdivisionLevels;
  settings.sparseThreshold = 1e-6f * float(asset.extentInFileUnits) * mm;
  for (Group& g : groups) {
    g.faces.flatGroupZero = scan.smoothingStatements;
    ImportedPart part;
    const std::string shapeName =
        obj.shapes[g.shape].name.empty() ? "shape" + std::to_string(g.shape) : obj.shapes[g.shape].name;
    if (g.material >= 0) {
      part.material = g.material;
      part.materialName = obj.materials[size_t(g.material)].name;
      part.name = shapesOfMaterial[g.material].size() > 1 ? shapeName + "/" + part.materialName : part.materialName;
    } else {
      part.name = obj.shapes[g.shape].name.empty() ? stem.substr(0, stem.find('.')) : shapeName;
    }
    part.sourceFaces = g.sourceFaces;
    buildPart(src, g.faces, settings, part, degenerate, asset.warnings);
    g.faces = {};
    if (part.mesh.indices.empty()) {
      asset.warnings.push_back("'" + path + "': part '" + part.name + "' has no triangles left; dropped");
      continue;
    }
    asset.parts.push_back(std::move(part));
  }
  if (degenerate)
    asset.warnings.push_back("'" + path + "': dropped " + std::to_string(degenerate) +
                             " degenerate (zero-area) triangles or faces");
  makePartNamesUnique(asset.parts);
  return asset;
}

}  // namespace eyetooth::meshio
