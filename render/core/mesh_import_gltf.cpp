// glTF 2.0 (.gltf / .glb) through tinygltf: every node with a mesh, node transforms
// baked in, TRIANGLES primitives, materials and textures, morph targets (sparse
// accessors applied here: tinygltf leaves them to the reader). Every accessor is
// bounds-checked before it is read.
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <map>
#include <numeric>

#include "render/core/mesh_gltf_accessors.h"
#include "render/core/mesh_import_internal.h"

namespace fs = std::filesystem;

namespace eyetooth::meshio {

namespace {

// Keeps the encoded bytes of data-URI images; buffer-view and external images are
// read after parsing (bounds-checked) or on demand (loadTextureOrChecker).
struct ImageBytes {
  std::map<int, std::vector<unsigned char>> dataUri;
};

bool keepImageBytes(tinygltf::Image* image, const int index, std::string*, std::string*, int, int,
                    const unsigned char* bytes, int size, void* user) {
  if (image->bufferView >= 0 || !image->uri.empty()) return true;
  if (bytes && size > 0) static_cast<ImageBytes*>(user)->dataUri[index].assign(bytes, bytes + size);
  return true;
}

std::string urlDecode(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
      out += char(std::stoi(s.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

std::string firstLine(std::string s) {
  s = s.substr(0, s.find('\n'));
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

glm::dmat4 localMatrix(const tinygltf::Node& n) {
  if (n.matrix.size() == 16) return glm::make_mat4(n.matrix.data());
  glm::dmat4 m(1.0);
  if (n.translation.size() == 3)
    m = glm::translate(m, glm::dvec3(n.translation[0], n.translation[1], n.translation[2]));
  if (n.rotation.size() == 4) {
    const glm::dquat q(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
    m *= glm::mat4_cast(glm::length(q) > 0.0 ? glm::normalize(q) : glm::dquat(1, 0, 0, 0));
  }
  if (n.scale.size() == 3) m = glm::scale(m, glm::dvec3(n.scale[0], n.scale[1], n.scale[2]));
  return m;
}

// One primitive, read and in world space (file units).
struct Primitive {
  std::string name, materialName;
  int material = -1;
  bool flip = false;
  std::vector<glm::vec3> positions, normals;
  std::vector<glm::vec2> uvs;
  std::vector<uint32_t> indices;
  std::vector<int> targets;                    // global morph index per target below
  std::vector<std::vector<glm::vec3>> dp, dn;  // per target, per vertex (dn may be empty)
};

}  // namespace

ImportedAsset importGltf(const std::string& path, const MeshImportOptions& options) {
  const MeshBytes file = MeshBytes::read(path, std::min<size_t>(kMaxMeshFileBytes, 0xFFFFFFFFu));
  const std::string_view bytes = file.view();
  std::string dir = fs::path(path).parent_path().string();
  if (dir.empty()) dir = ".";
  tinygltf::TinyGLTF loader;
  ImageBytes images;
  loader.SetImageLoader(keepImageBytes, &images);
  tinygltf::Model model;
  std::string err, warn;
  const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  if (!binary && endsWithNoCase(path, ".glb")) fail(path, "not a binary glTF file (no 'glTF' header)");
  if (!binary) {
    const size_t probe = std::min<size_t>(bytes.size(), 4096);
    if (std::memchr(bytes.data(), '\0', probe) != nullptr) fail(path, "not a glTF file (binary data)");
  }
  const bool ok =
      binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                           unsigned(bytes.size()), dir)
             : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), unsigned(bytes.size()), dir);
  if (!ok) fail(path, "not a valid glTF file: " + firstLine(err.empty() ? warn : err));

  ImportedAsset asset;
  asset.path = path;
  if (!options.blendshapeDir.empty())
    asset.warnings.push_back("'" + path + "': blendshape folders are for OBJ files; '" + options.blendshapeDir +
                             "' ignored (glTF has morph targets)");
  Accessors acc(path, model);

  // Materials and their textures.
  std::map<int, std::shared_ptr<const Image>> decoded;
  auto texture = [&](int textureIndex, const std::string& material) {
    TextureRef ref;
    if (textureIndex < 0) return ref;
    const std::string what = "material '" + material + "' texture " + std::to_string(textureIndex);
    if (size_t(textureIndex) >= model.textures.size() || model.textures[size_t(textureIndex)].source < 0 ||
        size_t(model.textures[size_t(textureIndex)].source) >= model.images.size()) {
      asset.warnings.push_back("'" + path + "': " + what + " does not exist; using a checker");
      ref.image = std::make_shared<const Image>(checkerImage());
      return ref;
    }
    const int ii = model.textures[size_t(textureIndex)].source;
    const tinygltf::Image& img = model.images[size_t(ii)];
    if (img.bufferView < 0 && !img.uri.empty()) {
      ref.path = fs::absolute(fs::path(dir) / urlDecode(img.uri)).lexically_normal().string();
      std::error_code ec;
      if (!fs::is_regular_file(ref.path, ec))
        asset.warnings.push_back("'" + path + "': " + what + ": '" + ref.path + "' not found; using a checker");
      return ref;
    }
    if (auto it = decoded.find(ii); it != decoded.end()) {
      ref.image = it->second;
      return ref;
    }
    const unsigned char* data = nullptr;
    size_t size = 0;
    if (img.bufferView >= 0) {
      data = acc.viewBytes(img.bufferView, size, "image " + std::to_string(ii));
    } else if (auto it = images.dataUri.find(ii); it != images.dataUri.end()) {
      data = it->second.data();
      size = it->second.size();
    }
    auto image = std::make_shared<Image>();
    std::string why = "no image data";
    if (!data || !decodeImageMemory(data, size, *image, why)) {
      asset.warnings.push_back("'" + path + "': " + what + " (embedded image " + std::to_string(ii) + "): " + why +
                               "; using a checker");
      *image = checkerImage();
    }
    ref.image = image;
    decoded[ii] = image;
    return ref;
  };
  for (size_t i = 0; i < model.materials.size(); ++i) {
    const tinygltf::Material& m = model.materials[i];
    ImportedMaterial im;
    im.name = m.name.empty() ? "material" + std::to_string(i) : m.name;
    const auto& f = m.pbrMetallicRoughness.baseColorFactor;
    if (f.size() >= 3) im.baseColor = {float(f[0]), float(f[1]), float(f[2])};
    im.baseColorTexture = texture(m.pbrMetallicRoughness.baseColorTexture.index, im.name);
    im.normalTexture = texture(m.normalTexture.index, im.name);
    int spec = m.pbrMetallicRoughness.metallicRoughnessTexture.index;
    if (auto it = m.extensions.find("KHR_materials_specular"); it != m.extensions.end()) {
      for (const char* key : {"specularColorTexture", "specularTexture"})
        if (it->second.Has(key) && it->second.Get(key).Has("index") && it->second.Get(key).Get("index").IsNumber()) {
          spec = it->second.Get(key).Get("index").GetNumberAsInt();
          break;
        }
    }
    im.specularTexture = texture(spec, im.name);
    asset.materials.push_back(std::move(im));
  }

  // Nodes of the default scene (or every root), depth first, transforms composed.
  std::vector<int> roots;
  if (!model.scenes.empty()) {
    const int s = model.defaultScene >= 0 && size_t(model.defaultScene) < model.scenes.size() ? model.defaultScene : 0;
    roots = model.scenes[size_t(s)].nodes;
  } else {
    std::vector<char> isChild(model.nodes.size(), 0);
    for (const auto& n : model.nodes)
      for (int c : n.children)
        if (c >= 0 && size_t(c) < model.nodes.size()) isChild[size_t(c)] = 1;
    for (size_t i = 0; i < model.nodes.size(); ++i)
      if (!isChild[i]) roots.push_back(int(i));
  }
  std::map<std::string, int> morphIndex;
  std::vector<Primitive> prims;
  std::vector<char> visited(model.nodes.size(), 0);
  std::vector<std::pair<int, glm::dmat4>> stack;
  for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back({*it, glm::dmat4(1.0)});
  while (!stack.empty()) {
    auto [ni, parent] = stack.back();
    stack.pop_back();
    if (ni < 0 || size_t(ni) >= model.nodes.size()) fail(path, "node " + std::to_string(ni) + " does not exist");
    if (visited[size_t(ni)]) continue;  // a node in two places (invalid glTF) or a cycle
    visited[size_t(ni)] = 1;
    const tinygltf::Node& node = model.nodes[size_t(ni)];
    const glm::dmat4 world = parent * localMatrix(node);
    for (auto c = node.children.rbegin(); c != node.children.rend(); ++c) stack.push_back({*c, world});
    if (node.mesh < 0) continue;
    if (size_t(node.mesh) >= model.meshes.size())
      fail(path, "node " + std::to_string(ni) + " names mesh " + std::to_string(node.mesh) + ", which does not exist");
    const tinygltf::Mesh& mesh = model.meshes[size_t(node.mesh)];
    const std::string base = !node.name.empty()   ? node.name
                             : !mesh.name.empty() ? mesh.name
                                                  : "node" + std::to_string(ni);
    const glm::dmat3 m3(world);
    const glm::dmat3 nm = glm::transpose(glm::inverse(m3));
    const bool flip = glm::determinant(m3) < 0.0;
    for (size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
      const tinygltf::Primitive& p = mesh.primitives[pi];
      const std::string what =
          "mesh " + std::to_string(node.mesh) + " '" + mesh.name + "' primitive " + std::to_string(pi);
      if (p.mode != TINYGLTF_MODE_TRIANGLES && p.mode != -1) {
        asset.warnings.push_back("'" + path + "': " + what + ": mode " + std::to_string(p.mode) +
                                 " is not TRIANGLES; skipped");
        continue;
      }
      auto pos = p.attributes.find("POSITION");
      if (pos == p.attributes.end()) {
        asset.warnings.push_back("'" + path + "': " + what + " has no POSITION; skipped");
        continue;
      }
      Primitive out;
      out.flip = flip;
      out.material = p.material >= 0 && size_t(p.material) < model.materials.size() ? p.material : -1;
      out.materialName = out.material >= 0 ? asset.materials[size_t(out.material)].name : "";
      out.name = mesh.primitives.size() > 1
                     ? base + "/" + (out.materialName.empty() ? "primitive" + std::to_string(pi) : out.materialName)
                     : base;
      const std::vector<float> P = acc.floats(pos->second, 3, what + " POSITION");
      const size_t nv = P.size() / 3;
      out.positions.resize(nv);
      for (size_t v = 0; v < nv; ++v)
        out.positions[v] = glm::vec3(world * glm::dvec4(P[3 * v], P[3 * v + 1], P[3 * v + 2], 1.0));
      std::vector<glm::vec3> objectNormals;
      if (auto n = p.attributes.find("NORMAL"); n != p.attributes.end()) {
        const std::vector<float> N = acc.floats(n->second, 3, what + " NORMAL");
        if (N.size() != P.size()) fail(path, what + ": NORMAL and POSITION counts differ");
        objectNormals.resize(nv);
        out.normals.resize(nv);
        for (size_t v = 0; v < nv; ++v) {
          objectNormals[v] = {N[3 * v], N[3 * v + 1], N[3 * v + 2]};
          const glm::vec3 w = glm::vec3(nm * glm::dvec3(objectNormals[v]));
          out.normals[v] = glm::length(w) > 0.0f ? glm::normalize(w) : w;
        }
      }
      if (auto t = p.attributes.find("TEXCOORD_0"); t != p.attributes.end()) {
        const std::vector<float> T = acc.floats(t->second, 2, what + " TEXCOORD_0");
        if (T.size() / 2 != nv) fail(path, what + ": TEXCOORD_0 and POSITION counts differ");
        out.uvs.resize(nv);
        for (size_t v = 0; v < nv; ++v) out.uvs[v] = {T[2 * v], 1.0f - T[2 * v + 1]};  // glTF v runs down
      }
      if (p.indices >= 0) {
        out.indices = acc.indices(p.indices, what + " indices");
      } else {
        out.indices.resize(nv);
        std::iota(out.indices.begin(), out.indices.end(), 0u);
      }
      for (size_t i = 0; i < out.indices.size(); ++i)
        if (out.indices[i] >= nv)
          fail(path, what + ": index " + std::to_string(out.indices[i]) + " at position " + std::to_string(i) +
                         " is out of range (" + std::to_string(nv) + " vertices)");
      if (out.indices.size() % 3) {
        asset.warnings.push_back("'" + path + "': " + what + ": index count is not a multiple of 3; the last " +
                                 std::to_string(out.indices.size() % 3) + " ignored");
        out.indices.resize(out.indices.size() - out.indices.size() % 3);
      }
      // Morph targets: names from mesh.extras.targetNames, shared by name across meshes.
      static const tinygltf::Value kNone;
      const tinygltf::Value& names = mesh.extras.Has("targetNames") ? mesh.extras.Get("targetNames") : kNone;
      for (size_t ti = 0; ti < p.targets.size(); ++ti) {
        std::string name = "target" + std::to_string(ti);
        if (names.IsArray() && ti < names.ArrayLen() && names.Get(int(ti)).IsString())
          name = names.Get(int(ti)).Get<std::string>();
        auto [mi, added] = morphIndex.emplace(name, int(asset.morphNames.size()));
        if (added) asset.morphNames.push_back(name);
        const auto& t = p.targets[ti];
        std::vector<glm::vec3> dp(nv, glm::vec3(0.0f)), dn;
        const std::string twhat = what + " target " + std::to_string(ti) + " '" + name + "'";
        if (auto a = t.find("POSITION"); a != t.end()) {
          const std::vector<float> D = acc.floats(a->second, 3, twhat + " POSITION");
          if (D.size() != P.size()) fail(path, twhat + ": POSITION count differs from the primitive's");
          for (size_t v = 0; v < nv; ++v) dp[v] = glm::vec3(m3 * glm::dvec3(D[3 * v], D[3 * v + 1], D[3 * v + 2]));
        }
        if (auto a = t.find("NORMAL"); a != t.end() && !objectNormals.empty()) {
          const std::vector<float> D = acc.floats(a->second, 3, twhat + " NORMAL");
          if (D.size() != P.size()) fail(path, twhat + ": NORMAL count differs from the primitive's");
          dn.resize(nv);
          for (size_t v = 0; v < nv; ++v) {
            const glm::vec3 ne =
                glm::vec3(nm * glm::dvec3(objectNormals[v] + glm::vec3(D[3 * v], D[3 * v + 1], D[3 * v + 2])));
            dn[v] = (glm::length(ne) > 0.0f ? glm::normalize(ne) : ne) - out.normals[v];
          }
        }
        out.targets.push_back(mi->second);
        out.dp.push_back(std::move(dp));
        out.dn.push_back(std::move(dn));
      }
      prims.push_back(std::move(out));
    }
  }

  // Units: glTF is metres unless told otherwise.
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const Primitive& p : prims)
    for (const glm::vec3& v : p.positions) lo = glm::min(lo, v), hi = glm::max(hi, v);
  asset.extentInFileUnits = prims.empty() ? 0.0 : double(std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z}));
  asset.units = options.units == MeshUnits::Auto ? MeshUnits::Metres : options.units;
  asset.unitsGuessed = false;
  const float mm = float(millimetresPer(asset.units));

  size_t estimate = 0;
  for (const Primitive& p : prims) {
    size_t t = p.indices.size() / 3;
    for (int l = 0; l < options.subdivisionLevels; ++l) t *= 4;
    estimate += options.subdivisionLevels ? t * 3 / 2 : t;
  }
  if (estimate > options.maxTriangles)
    fail(path, std::to_string(estimate) + " triangles" + (options.subdivisionLevels ? " after subdivision" : "") +
                   ", more than the limit of " + std::to_string(options.maxTriangles));

  BuildSettings settings;
  settings.subdivisionLevels = options.subdivisionLevels;
  settings.sparseThreshold = 0.0f;  // keep every delta the file stores
  size_t degenerate = 0;
  for (Primitive& p : prims) {
    for (glm::vec3& v : p.positions) v *= mm;
    for (auto& d : p.dp)
      for (glm::vec3& v : d) v *= mm;
    const size_t nv = p.positions.size();
    PolySource src;
    src.positions = &p.positions;
    src.uvs = p.uvs.empty() ? nullptr : &p.uvs;
    src.normals = p.normals.empty() ? nullptr : &p.normals;
    for (size_t t = 0; t < p.targets.size(); ++t)
      src.targets.push_back({p.targets[t], &p.dp[t], p.dn[t].empty() ? nullptr : &p.dn[t]});
    PolyFaces faces;
    const size_t nt = p.indices.size() / 3;
    faces.faceSizes.assign(nt, 3);
    faces.cornerPos = p.indices;
    faces.cornerUv.assign(p.indices.begin(), p.indices.end());
    faces.cornerNormal.assign(p.indices.size(), -1);
    if (src.normals) faces.cornerNormal.assign(p.indices.begin(), p.indices.end());
    faces.faceSmooth.assign(nt, 0);
    faces.flatGroupZero = true;  // no normals: glTF asks for flat normals
    if (options.subdivisionLevels > 0) {
      // Subdivision needs the topology that UV seams split: weld vertices that coincide
      // in the base shape and in every morph target.
      std::vector<uint32_t> order(nv), rep(nv);
      std::iota(order.begin(), order.end(), 0u);
      auto key = [&](uint32_t v, size_t k) { return k == 0 ? p.positions[v] : p.dp[k - 1][v]; };
      auto less = [&](uint32_t a, uint32_t b) {
        for (size_t k = 0; k <= p.dp.size(); ++k) {
          const glm::vec3 x = key(a, k), y = key(b, k);
          if (x.x != y.x) return x.x < y.x;
          if (x.y != y.y) return x.y < y.y;
          if (x.z != y.z) return x.z < y.z;
        }
        return false;
      };
      std::sort(order.begin(), order.end(), less);
      for (size_t i = 0; i < nv; ++i)
        rep[order[i]] = i > 0 && !less(order[i - 1], order[i]) ? rep[order[i - 1]] : order[i];
      for (uint32_t& c : faces.cornerPos) c = rep[c];
      faces.faceSmooth.assign(nt, 1);
      faces.flatGroupZero = false;
    }
    ImportedPart part;
    part.name = p.name;
    part.material = p.material;
    part.materialName = p.materialName;
    part.sourceFaces = nt;
    settings.flipWinding = p.flip;
    buildPart(src, faces, settings, part, degenerate, asset.warnings);
    p = Primitive();
    if (part.mesh.indices.empty()) {
      asset.warnings.push_back("'" + path + "': part '" + part.name + "' has no triangles; dropped");
      continue;
    }
    asset.parts.push_back(std::move(part));
  }
  if (degenerate)
    asset.warnings.push_back("'" + path + "': dropped " + std::to_string(degenerate) +
                             " degenerate (zero-area) triangles");
  makePartNamesUnique(asset.parts);
  return asset;
}

}  // namespace eyetooth::meshio
