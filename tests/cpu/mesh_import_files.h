// Mesh files the mesh-import tests write themselves (OBJ, MTL, glTF, PNG, .xz) and small
// queries on what importMesh returns: shared by test_mesh_import.cpp and
// test_mesh_import_bad_input.cpp.
#pragma once
#include <gtest/gtest.h>
#include <lzma.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "render/core/image.h"
#include "render/core/mesh_import.h"

namespace eyetooth::test {

namespace fs = std::filesystem;
using json = nlohmann::json;

// A fresh folder per test under build/test-output/mesh_import/.
inline fs::path testDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(info->test_suite_name()) + "." + info->name();
  for (char& c : name)
    if (c == '/') c = '_';
  const fs::path d = fs::path(EYETOOTH_TEST_OUTPUT_DIR) / "mesh_import" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

inline std::string write(const fs::path& p, const std::string& s) {
  // A new file, not a truncated one: ext4 flushes truncated files on close (auto_da_alloc),
  // which made the fuzz loop below 50x slower.
  std::error_code ec;
  fs::remove(p, ec);
  std::ofstream(p, std::ios::binary) << s;
  return p.string();
}

inline std::string readBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

inline std::string xz(const std::string& s) {
  std::string out(lzma_stream_buffer_bound(s.size()), '\0');
  size_t pos = 0;
  EXPECT_EQ(lzma_easy_buffer_encode(6, LZMA_CHECK_CRC64, nullptr, reinterpret_cast<const uint8_t*>(s.data()), s.size(),
                                    reinterpret_cast<uint8_t*>(out.data()), &pos, out.size()),
            LZMA_OK);
  out.resize(pos);
  return out;
}

inline const ImportedPart* part(const ImportedAsset& a, const std::string& name) {
  for (const auto& p : a.parts)
    if (p.name == name) return &p;
  return nullptr;
}

inline std::vector<std::string> partNames(const ImportedAsset& a) {
  std::vector<std::string> n;
  for (const auto& p : a.parts) n.push_back(p.name);
  return n;
}

inline bool anyWarning(const ImportedAsset& a, const std::string& text) {
  for (const auto& w : a.warnings)
    if (w.find(text) != std::string::npos) return true;
  return false;
}

// The message of the MeshImportError importMesh throws (a test failure if none).
inline std::string importError(const std::string& path, const MeshImportOptions& o = {}) {
  try {
    importMesh(path, o);
  } catch (const MeshImportError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a MeshImportError: " << e.what();
    return e.what();
  }
  ADD_FAILURE() << path << " loaded without an error";
  return "";
}

// The vertex of `p` at `pos` (mm), or -1.
inline int vertexAt(const MeshData& m, glm::vec3 pos, float tol = 1e-4f) {
  for (size_t i = 0; i < m.positions.size(); ++i)
    if (glm::length(m.positions[i] - pos) < tol) return int(i);
  return -1;
}

inline const MorphTarget* morph(const MeshData& m, int target) {
  for (const auto& t : m.morphs)
    if (t.target == target) return &t;
  return nullptr;
}

inline glm::vec3 faceNormal(const MeshData& m, size_t tri) {
  const glm::vec3 a = m.positions[m.indices[3 * tri]], b = m.positions[m.indices[3 * tri + 1]],
                  c = m.positions[m.indices[3 * tri + 2]];
  return glm::normalize(glm::cross(b - a, c - a));
}

// An axis-aligned cube of side 2 (mm) as quads; `header` goes between the vertices and faces
// of each face ("s 3", "s off", ...) via `perFace(i)`.
inline std::string cubeObj(const std::function<std::string(int)>& perFace, bool uvs = false) {
  std::string s = "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n";
  if (uvs) s += "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n";
  const int f[6][4] = {{1, 4, 3, 2}, {5, 6, 7, 8}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 4, 8, 7}, {4, 1, 5, 8}};
  for (int i = 0; i < 6; ++i) {
    s += perFace(i);
    s += "f";
    for (int k = 0; k < 4; ++k)
      s += " " + std::to_string(f[i][k]) + (uvs ? "/" + std::to_string(k + 1) : std::string());
    s += "\n";
  }
  return s;
}

inline MeshImportOptions mm() {
  MeshImportOptions o;
  o.units = MeshUnits::Millimetres;
  return o;
}

// A UV sphere (radius 10) whose seam shares position indices: the last column of UVs
// reuses the first column's vertices. Triangle fans at the poles.
inline std::string sphereObj(int seg, int rings) {
  std::string s;
  const double pi = 3.14159265358979323846;
  s += "v 0 10 0\n";  // 1: north pole
  for (int r = 1; r < rings; ++r)
    for (int k = 0; k < seg; ++k) {
      const double th = pi * r / rings, ph = 2 * pi * k / seg;
      s += "v " + std::to_string(10 * std::sin(th) * std::sin(ph)) + " " + std::to_string(10 * std::cos(th)) + " " +
           std::to_string(10 * std::sin(th) * std::cos(ph)) + "\n";
    }
  s += "v 0 -10 0\n";
  const int south = 2 + (rings - 1) * seg;
  for (int r = 0; r <= rings; ++r)
    for (int k = 0; k <= seg; ++k)
      s += "vt " + std::to_string(double(k) / seg) + " " + std::to_string(1.0 - double(r) / rings) + "\n";
  auto v = [&](int r, int k) { return r == 0 ? 1 : r == rings ? south : 2 + (r - 1) * seg + (k % seg); };
  auto t = [&](int r, int k) { return 1 + r * (seg + 1) + k; };
  auto c = [&](int r, int k) { return " " + std::to_string(v(r, k)) + "/" + std::to_string(t(r, k)); };
  for (int r = 0; r < rings; ++r)
    for (int k = 0; k < seg; ++k) {
      if (r == 0)
        s += "f" + c(0, k) + c(1, k) + c(1, k + 1) + "\n";
      else if (r == rings - 1)
        s += "f" + c(r, k) + c(r + 1, k) + c(r, k + 1) + "\n";
      else
        s += "f" + c(r, k) + c(r + 1, k) + c(r + 1, k + 1) + c(r, k + 1) + "\n";
    }
  return s;
}


// OBJ blendshape folders

// Two quads (mm): vertices 1..6; `smile` lifts vertex 6 out of the plane by 2 mm, `blink`
// moves vertex 1 in the plane by 0.5 mm.
inline std::string quadsObj(const std::vector<glm::vec3>& moved = {}) {
  std::vector<glm::vec3> v = {{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0}, {20, 0, 0}, {20, 10, 0}};
  for (size_t i = 0; i < moved.size(); ++i) v[i] += moved[i];
  std::string s = "mtllib q.mtl\n";
  for (const auto& p : v)
    s += "v " + std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + "\n";
  return s + "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl left\nf 1/1 2/2 3/3 4/4\nusemtl right\nf 2/1 5/2 6/3 3/4\n";
}

inline std::string writeQuadsWithShapes(const fs::path& d) {
  write(d / "q.mtl", "newmtl left\nKd 1 0 0\nnewmtl right\nKd 0 0 1\n");
  fs::create_directories(d / "shapes");
  write(d / "shapes" / "smile.obj", quadsObj({{}, {}, {}, {}, {}, {0, 0, 2}}));
  write(d / "shapes" / "blink.obj.xz", xz(quadsObj({{0.5f, 0, 0}})));
  write(d / "shapes" / "notes.txt", "not a blendshape");
  return write(d / "q.obj", quadsObj());
}


// glTF


inline std::string base64(const std::string& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < in.size(); i += 3) {
    uint32_t n = uint32_t(uint8_t(in[i])) << 16;
    if (i + 1 < in.size()) n |= uint32_t(uint8_t(in[i + 1])) << 8;
    if (i + 2 < in.size()) n |= uint32_t(uint8_t(in[i + 2]));
    out += k[(n >> 18) & 63];
    out += k[(n >> 12) & 63];
    out += i + 1 < in.size() ? k[(n >> 6) & 63] : '=';
    out += i + 2 < in.size() ? k[n & 63] : '=';
  }
  return out;
}

// glTF JSON plus one buffer, built by hand (independent of the code under test).
struct GltfFile {
  json j = {{"asset", {{"version", "2.0"}}}};
  std::string bin;
  int view(const void* data, size_t n) {
    while (bin.size() % 4) bin += '\0';
    j["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", n}});
    bin.append(static_cast<const char*>(data), n);
    return int(j["bufferViews"].size() - 1);
  }
  int accessor(const std::vector<float>& v, const char* type, int comps) {
    j["accessors"].push_back({{"bufferView", view(v.data(), v.size() * 4)},
                              {"componentType", 5126},
                              {"count", v.size() / size_t(comps)},
                              {"type", type}});
    return int(j["accessors"].size() - 1);
  }
  int indices(const std::vector<uint16_t>& v) {
    j["accessors"].push_back({{"bufferView", view(v.data(), v.size() * 2)},
                              {"componentType", 5123},
                              {"count", v.size()},
                              {"type", "SCALAR"}});
    return int(j["accessors"].size() - 1);
  }
  std::string text() {
    json out = j;
    out["buffers"] =
        json::array({{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin)}}});
    return out.dump();
  }
};

inline std::string pngBytes(const fs::path& d, int w, int h) {
  Image img(w, h, 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float* p = img.at(x, y);
      p[0] = x / float(w - 1), p[1] = y / float(h - 1), p[2] = 0.0f, p[3] = 1.0f;
    }
  writeImage((d / "tmp.png").string(), img);
  const std::string b = readBytes(d / "tmp.png");
  fs::remove(d / "tmp.png");
  return b;
}

// A 0.1 m square at y = 1 m (node translation), as two primitives with two materials;
// no normals; a dense morph target moving vertex 1 and a sparse one moving vertex 3.
inline std::string writeQuadGltf(const fs::path& d) {
  GltfFile g;
  const int pos = g.accessor({0, 0, 0, 0.1f, 0, 0, 0.1f, 0.1f, 0, 0, 0.1f, 0}, "VEC3", 3);
  const int uv = g.accessor({0, 0, 1, 0, 1, 1, 0, 1}, "VEC2", 2);
  const int a = g.indices({0, 1, 2}), b = g.indices({0, 2, 3});
  const int dense = g.accessor({0, 0, 0, 0, 0.01f, 0, 0, 0, 0, 0, 0, 0}, "VEC3", 3);
  const uint32_t sparseIndex = 3;
  const float sparseValue[3] = {0.002f, 0, 0};
  const int iv = g.view(&sparseIndex, 4), vv = g.view(sparseValue, 12);
  g.j["accessors"].push_back(
      {{"componentType", 5126},
       {"count", 4},
       {"type", "VEC3"},
       {"sparse",
        {{"count", 1}, {"indices", {{"bufferView", iv}, {"componentType", 5125}}}, {"values", {{"bufferView", vv}}}}}});
  const int sparse = int(g.j["accessors"].size() - 1);
  const std::string png = pngBytes(d, 4, 2);
  const int pngView = g.view(png.data(), png.size());
  g.j["images"] = json::array({{{"bufferView", pngView}, {"mimeType", "image/png"}},
                               {{"uri", "missing%20map.png"}},
                               {{"uri", "data:image/png;base64," + base64(png)}}});
  g.j["textures"] = json::array({{{"source", 0}}, {{"source", 1}}, {{"source", 2}}});
  g.j["materials"] =
      json::array({{{"name", "matA"},
                    {"pbrMetallicRoughness", {{"baseColorFactor", {1, 0, 0, 1}}, {"baseColorTexture", {{"index", 0}}}}},
                    {"normalTexture", {{"index", 2}}}},
                   {{"name", "matB"}, {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 1}}}}}}});
  json targets = json::array({{{"POSITION", dense}}, {{"POSITION", sparse}}});
  g.j["meshes"] = json::array({{{"name", "quad"},
                                {"primitives", json::array({{{"attributes", {{"POSITION", pos}, {"TEXCOORD_0", uv}}},
                                                             {"indices", a},
                                                             {"material", 0},
                                                             {"targets", targets}},
                                                            {{"attributes", {{"POSITION", pos}, {"TEXCOORD_0", uv}}},
                                                             {"indices", b},
                                                             {"material", 1},
                                                             {"targets", targets}}})},
                                {"extras", {{"targetNames", {"dense", "sparse"}}}}}});
  g.j["nodes"] = json::array({{{"name", "Quad"}, {"mesh", 0}, {"translation", {0, 1, 0}}}});
  g.j["scenes"] = json::array({{{"nodes", {0}}}});
  return write(d / "quad.gltf", g.text());
}


}  // namespace eyetooth::test
