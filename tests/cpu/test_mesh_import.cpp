// Mesh import (render/core/mesh_import.h): OBJ + MTL and glTF files the tests write
// themselves, the shipped ICT head, the glb writer's round trip, and every bad input
// (a MeshImportError naming the file, never a crash).
// [SECTION] index: OBJ parts and welding · normals and tangents · units · OBJ blendshape
// folders · subdivision · glTF · writeGlb round trip · the shipped head · warnings and
// textures · bad input (corpus, directories, truncated and corrupted files).
#include <gtest/gtest.h>
#include <lzma.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "render/core/image.h"
#include "render/core/mesh_import.h"

using namespace eyetooth;
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// A fresh folder per test under build/test-output/mesh_import/.
fs::path testDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(info->test_suite_name()) + "." + info->name();
  for (char& c : name)
    if (c == '/') c = '_';
  const fs::path d = fs::path(EYETOOTH_TEST_OUTPUT_DIR) / "mesh_import" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string write(const fs::path& p, const std::string& s) {
  // A new file, not a truncated one: ext4 flushes truncated files on close (auto_da_alloc),
  // which made the fuzz loop below 50x slower.
  std::error_code ec;
  fs::remove(p, ec);
  std::ofstream(p, std::ios::binary) << s;
  return p.string();
}

std::string readBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string xz(const std::string& s) {
  std::string out(lzma_stream_buffer_bound(s.size()), '\0');
  size_t pos = 0;
  EXPECT_EQ(lzma_easy_buffer_encode(6, LZMA_CHECK_CRC64, nullptr, reinterpret_cast<const uint8_t*>(s.data()), s.size(),
                                    reinterpret_cast<uint8_t*>(out.data()), &pos, out.size()),
            LZMA_OK);
  out.resize(pos);
  return out;
}

const ImportedPart* part(const ImportedAsset& a, const std::string& name) {
  for (const auto& p : a.parts)
    if (p.name == name) return &p;
  return nullptr;
}

std::vector<std::string> partNames(const ImportedAsset& a) {
  std::vector<std::string> n;
  for (const auto& p : a.parts) n.push_back(p.name);
  return n;
}

bool anyWarning(const ImportedAsset& a, const std::string& text) {
  for (const auto& w : a.warnings)
    if (w.find(text) != std::string::npos) return true;
  return false;
}

// The message of the MeshImportError importMesh throws (a test failure if none).
std::string importError(const std::string& path, const MeshImportOptions& o = {}) {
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
int vertexAt(const MeshData& m, glm::vec3 pos, float tol = 1e-4f) {
  for (size_t i = 0; i < m.positions.size(); ++i)
    if (glm::length(m.positions[i] - pos) < tol) return int(i);
  return -1;
}

const MorphTarget* morph(const MeshData& m, int target) {
  for (const auto& t : m.morphs)
    if (t.target == target) return &t;
  return nullptr;
}

glm::vec3 faceNormal(const MeshData& m, size_t tri) {
  const glm::vec3 a = m.positions[m.indices[3 * tri]], b = m.positions[m.indices[3 * tri + 1]],
                  c = m.positions[m.indices[3 * tri + 2]];
  return glm::normalize(glm::cross(b - a, c - a));
}

// An axis-aligned cube of side 2 (mm) as quads; `header` goes between the vertices and faces
// of each face ("s 3", "s off", ...) via `perFace(i)`.
std::string cubeObj(const std::function<std::string(int)>& perFace, bool uvs = false) {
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

MeshImportOptions mm() {
  MeshImportOptions o;
  o.units = MeshUnits::Millimetres;
  return o;
}

// A UV sphere (radius 10) whose seam shares position indices: the last column of UVs
// reuses the first column's vertices. Triangle fans at the poles.
std::string sphereObj(int seg, int rings) {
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

}  // namespace

// ---------------------------------------------------------------------------------------
// OBJ: parts, names, materials, welding

TEST(MeshImportObj, SplitsPartsPerMaterialAndNamesThemAfterIt) {
  const fs::path d = testDir();
  write(d / "m.mtl",
        "newmtl M_Skin\nKd 0.5 0.25 0.125\nmap_Kd tex/skin.png\nbump -bm 0.5 skin_n.png\nmap_Ks spec.png\n"
        "newmtl M_Teeth\nKd 0.9 0.9 0.9\n");
  const std::string obj = write(d / "head.obj",
                                "mtllib m.mtl\nv 0 0 0\nv 10 0 0\nv 10 10 0\nv 0 10 0\nv 20 0 0\nv 20 10 0\n"
                                "usemtl M_Skin\nf 1 2 3 4\nusemtl M_Teeth\nf 2 5 6\nusemtl M_Skin\nf 2 6 3\n");
  const ImportedAsset a = importMesh(obj, mm());
  EXPECT_EQ(partNames(a), (std::vector<std::string>{"M_Skin", "M_Teeth"}));
  ASSERT_EQ(a.materials.size(), 2u);
  const ImportedPart& skin = *part(a, "M_Skin");
  EXPECT_EQ(skin.materialName, "M_Skin");
  EXPECT_EQ(a.materials[size_t(skin.material)].name, "M_Skin");
  EXPECT_EQ(skin.sourceFaces, 2u);
  EXPECT_EQ(skin.mesh.indices.size(), 9u);    // a quad and a triangle
  EXPECT_EQ(skin.mesh.positions.size(), 5u);  // welded: vertices 1, 2, 3, 4, 6
  EXPECT_EQ(part(a, "M_Teeth")->mesh.positions.size(), 3u);
  const ImportedMaterial& m = a.materials[size_t(skin.material)];
  EXPECT_EQ(m.baseColor, glm::vec3(0.5f, 0.25f, 0.125f));
  EXPECT_EQ(m.baseColorTexture.path, fs::absolute(d / "tex/skin.png").lexically_normal().string());
  EXPECT_EQ(m.normalTexture.path, fs::absolute(d / "skin_n.png").lexically_normal().string());
  EXPECT_EQ(m.specularTexture.path, fs::absolute(d / "spec.png").lexically_normal().string());
  EXPECT_FALSE(a.materials[1].baseColorTexture.present());
}

TEST(MeshImportObj, SeveralObjectsWithOneMaterialAreNamedObjectSlashMaterial) {
  const fs::path d = testDir();
  write(d / "m.mtl", "newmtl skin\nnewmtl eye\n");
  const std::string obj = write(d / "two.obj",
                                "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                "o left\nusemtl skin\nf 1 2 3\nusemtl eye\nf 1 3 4\no right\nusemtl skin\nf 1 2 4\n");
  const ImportedAsset a = importMesh(obj, mm());
  EXPECT_EQ(partNames(a), (std::vector<std::string>{"left/skin", "eye", "right/skin"}));
}

TEST(MeshImportObj, WeldsPerPositionUvNormalTriple) {
  const fs::path d = testDir();
  // Two quads sharing an edge; the second quad's UVs differ along the shared edge (a seam).
  const std::string obj = write(d / "w.obj",
                                "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\n"
                                "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.5 0\nvt 0.5 1\n"
                                "vn 0 0 1\n"
                                "f 1/1/1 2/2/1 3/3/1 4/4/1\nf 2/5/1 5/2/1 6/3/1 3/6/1\n");
  const ImportedAsset a = importMesh(obj, mm());
  ASSERT_EQ(a.parts.size(), 1u);
  // 6 positions, the two on the seam twice (different UVs): 8 vertices.
  EXPECT_EQ(a.parts[0].mesh.positions.size(), 8u);
  EXPECT_EQ(a.parts[0].mesh.indices.size(), 12u);
  for (const glm::vec3& n : a.parts[0].mesh.normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));  // the file's normals
}

// ---------------------------------------------------------------------------------------
// Normals and tangents

TEST(MeshImportNormals, CubeWithSmoothingGroupPerFaceHasFaceNormals) {
  const fs::path d = testDir();
  for (const std::string mode : {"groups", "off"}) {
    const std::string obj =
        write(d / ("cube_" + mode + ".obj"), cubeObj([&](int i) {
                return mode == "groups" ? "s " + std::to_string(i + 1) + "\n" : std::string(i == 0 ? "s off\n" : "");
              }));
    const ImportedAsset a = importMesh(obj, mm());
    const MeshData& m = a.parts.at(0).mesh;
    EXPECT_EQ(m.positions.size(), 24u) << mode << ": each corner once per face";
    for (size_t t = 0; t < m.indices.size() / 3; ++t)
      for (int k = 0; k < 3; ++k)
        EXPECT_LT(glm::length(m.normals[m.indices[3 * t + k]] - faceNormal(m, t)), 1e-6f) << mode;
  }
}

TEST(MeshImportNormals, CubeWithoutSmoothingStatementsIsSmooth) {
  const fs::path d = testDir();
  const ImportedAsset a = importMesh(write(d / "cube.obj", cubeObj([](int) { return ""; })), mm());
  const MeshData& m = a.parts.at(0).mesh;
  ASSERT_EQ(m.positions.size(), 8u);
  for (size_t v = 0; v < 8; ++v)  // angle-weighted: the diagonal through the corner
    EXPECT_LT(glm::length(m.normals[v] - glm::normalize(m.positions[v])), 1e-6f);
}

TEST(MeshImportNormals, SphereNormalsAreRadialWithNoSeamAtTheUvSeam) {
  const fs::path d = testDir();
  const ImportedAsset a = importMesh(write(d / "sphere.obj", sphereObj(32, 16)), mm());
  const MeshData& m = a.parts.at(0).mesh;
  std::map<std::tuple<float, float, float>, std::vector<size_t>> byPosition;
  for (size_t v = 0; v < m.positions.size(); ++v) {
    // 32x16 facets: a vertex normal is within ~0.5° of radial
    EXPECT_GT(glm::dot(m.normals[v], glm::normalize(m.positions[v])), 0.9999f);
    byPosition[{m.positions[v].x, m.positions[v].y, m.positions[v].z}].push_back(v);
  }
  size_t seamVertices = 0;
  for (const auto& [p, vs] : byPosition)
    for (size_t k = 1; k < vs.size(); ++k, ++seamVertices) EXPECT_EQ(m.normals[vs[k]], m.normals[vs[0]]);
  EXPECT_GE(seamVertices, 15u) << "the seam column (and poles) is split by UVs";
}

TEST(MeshImportNormals, SmoothKeyWeldsVerticesSplitBySeams) {
  // A hinge of two triangles whose shared edge is stored twice (vertices 1,2 and 4,5).
  MeshData m;
  m.positions = {{0, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 1, 0}, {0, 0, 1}, {1, 0, 0}};
  m.indices = {0, 2, 1, 3, 4, 5};
  computeNormals(m);
  EXPECT_NE(m.normals[1], m.normals[3]);
  computeNormals(m, {0, 1, 2, 1, 2, 5});
  EXPECT_EQ(m.normals[1], m.normals[3]);
  EXPECT_EQ(m.normals[2], m.normals[4]);
  // angle-weighted at (0,1,0): face (-1,0,0) with its 45° corner, face (1,1,1)/sqrt(3) with its 60° one
  const float pi = 3.14159265f;
  const glm::vec3 expected = glm::normalize(pi / 4 * glm::vec3(-1, 0, 0) + pi / 3 * glm::normalize(glm::vec3(1, 1, 1)));
  EXPECT_LT(glm::length(m.normals[1] - expected), 1e-6f);
}

TEST(MeshImportTangents, OrthonormalWithHandednessFromTheUvs) {
  const fs::path d = testDir();
  // The same quad twice: u along +x, then mirrored (u along -x). v along +y both times.
  const std::string obj = write(d / "t.obj",
                                "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                                "g plain\nf 1/1 2/2 3/3 4/4\ng mirrored\nf 1/2 2/1 3/4 4/3\n");
  const ImportedAsset a = importMesh(obj, mm());
  for (const std::string name : {"plain", "mirrored"}) {
    const MeshData& m = part(a, name)->mesh;
    for (size_t v = 0; v < m.positions.size(); ++v) {
      const glm::vec3 t(m.tangents[v]);
      EXPECT_NEAR(glm::length(t), 1.0f, 1e-6f);
      EXPECT_NEAR(glm::dot(t, m.normals[v]), 0.0f, 1e-6f);
      const glm::vec3 bitangent = m.tangents[v].w * glm::cross(m.normals[v], t);
      EXPECT_LT(glm::length(bitangent - glm::vec3(0, 1, 0)), 1e-5f) << name << ": b = w n x t follows +v";
      EXPECT_LT(glm::length(t - glm::vec3(name == "plain" ? 1.0f : -1.0f, 0, 0)), 1e-5f) << name;
      EXPECT_EQ(m.tangents[v].w, name == "plain" ? 1.0f : -1.0f) << name;
    }
  }
}

// ---------------------------------------------------------------------------------------
// Units

TEST(MeshImportUnits, HeadSizedObjIsGuessedAndConvertedToMillimetres) {
  const fs::path d = testDir();
  struct Case {
    double size;
    MeshUnits expect;
  };
  for (const Case& c :
       {Case{0.25, MeshUnits::Metres}, Case{33.8, MeshUnits::Centimetres}, Case{250, MeshUnits::Millimetres}}) {
    const std::string s = std::to_string(c.size);
    const std::string obj = write(d / ("h" + s + ".obj"), "v 0 0 0\nv " + s + " 0 0\nv 0 " + s + " 0\nf 1 2 3\n");
    const ImportedAsset a = importMesh(obj);
    EXPECT_EQ(a.units, c.expect) << c.size;
    EXPECT_TRUE(a.unitsGuessed);
    EXPECT_NEAR(a.extentInFileUnits, c.size, 1e-6 * c.size);
    EXPECT_NEAR(a.parts[0].mesh.positions[1].x, c.size * millimetresPer(c.expect), 1e-3) << c.size;
  }
  MeshImportOptions inches;
  inches.units = MeshUnits::Inches;
  const ImportedAsset a = importMesh((d / "h33.800000.obj").string(), inches);
  EXPECT_FALSE(a.unitsGuessed);
  EXPECT_NEAR(a.parts[0].mesh.positions[1].x, 33.8 * 25.4, 1e-3);
}

// ---------------------------------------------------------------------------------------
// OBJ blendshape folders

namespace {

// Two quads (mm): vertices 1..6; `smile` lifts vertex 6 out of the plane by 2 mm, `blink`
// moves vertex 1 in the plane by 0.5 mm.
std::string quadsObj(const std::vector<glm::vec3>& moved = {}) {
  std::vector<glm::vec3> v = {{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0}, {20, 0, 0}, {20, 10, 0}};
  for (size_t i = 0; i < moved.size(); ++i) v[i] += moved[i];
  std::string s = "mtllib q.mtl\n";
  for (const auto& p : v)
    s += "v " + std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + "\n";
  return s + "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl left\nf 1/1 2/2 3/3 4/4\nusemtl right\nf 2/1 5/2 6/3 3/4\n";
}

std::string writeQuadsWithShapes(const fs::path& d) {
  write(d / "q.mtl", "newmtl left\nKd 1 0 0\nnewmtl right\nKd 0 0 1\n");
  fs::create_directories(d / "shapes");
  write(d / "shapes" / "smile.obj", quadsObj({{}, {}, {}, {}, {}, {0, 0, 2}}));
  write(d / "shapes" / "blink.obj.xz", xz(quadsObj({{0.5f, 0, 0}})));
  write(d / "shapes" / "notes.txt", "not a blendshape");
  return write(d / "q.obj", quadsObj());
}

}  // namespace

TEST(MeshImportBlendshapes, ObjFolderWeightsMoveExactlyTheVerticesTheyShould) {
  const fs::path d = testDir();
  MeshImportOptions o = mm();
  o.blendshapeDir = (d / "shapes").string();
  const ImportedAsset a = importMesh(writeQuadsWithShapes(d), o);
  ASSERT_EQ(a.morphNames, (std::vector<std::string>{"blink", "smile"}));  // sorted by file name
  const MeshData& right = part(a, "right")->mesh;
  const MeshData& left = part(a, "left")->mesh;
  const int lifted = vertexAt(right, {20, 10, 0});
  ASSERT_GE(lifted, 0);
  std::vector<glm::vec3> p, n;
  applyMorphs(right, {0.0f, 1.0f}, p, n);
  for (size_t v = 0; v < p.size(); ++v)
    EXPECT_EQ(p[v], right.positions[v] + (int(v) == lifted ? glm::vec3(0, 0, 2) : glm::vec3(0.0f))) << v;
  applyMorphs(right, {0.0f, 0.5f}, p, n);
  EXPECT_EQ(p[size_t(lifted)], glm::vec3(20, 10, 1));
  // blink moves vertex 1 (only in the left part) by exactly 0.5 mm along x
  EXPECT_EQ(morph(right, 0), nullptr) << "blink does not move the right part";
  const int corner = vertexAt(left, {0, 0, 0});
  applyMorphs(left, {1.0f, 1.0f}, p, n);
  for (size_t v = 0; v < p.size(); ++v)
    EXPECT_EQ(p[v], left.positions[v] + (int(v) == corner ? glm::vec3(0.5f, 0, 0) : glm::vec3(0.0f))) << v;
  // smile's normals: the lifted corner's neighbours tilt; applyMorphs gives the expression's normals
  const MorphTarget* smile = morph(right, 1);
  ASSERT_NE(smile, nullptr);
  EXPECT_GT(smile->indices.size(), 1u) << "neighbours whose normals change are listed";
  EXPECT_EQ(smile->deltaNormals.size(), smile->indices.size());
  MeshData expr = right;
  expr.positions[size_t(lifted)] += glm::vec3(0, 0, 2);
  computeNormals(expr);
  applyMorphs(right, {0.0f, 1.0f}, p, n);
  for (size_t v = 0; v < n.size(); ++v) EXPECT_LT(glm::length(n[v] - expr.normals[v]), 1e-5f) << v;
  // blink moves vertex 1 in the plane: no normal changes, so only that vertex is listed
  ASSERT_NE(morph(left, 0), nullptr);
  EXPECT_EQ(morph(left, 0)->indices, std::vector<uint32_t>{uint32_t(corner)});
}

TEST(MeshImportBlendshapes, VertexCountMismatchIsRefusedNamingBothCounts) {
  const fs::path d = testDir();
  const std::string base = writeQuadsWithShapes(d);
  fs::create_directories(d / "bad");
  const std::string shortOne = write(d / "bad" / "short.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 1\nv 2 2 2\nf 1 2 3\n");
  MeshImportOptions o = mm();
  o.blendshapeDir = (d / "bad").string();
  const std::string e = importError(base, o);
  EXPECT_NE(e.find(shortOne), std::string::npos) << e;
  EXPECT_NE(e.find("5 vertices"), std::string::npos) << e;
  EXPECT_NE(e.find("has 6"), std::string::npos) << e;
}

TEST(MeshImportBlendshapes, FolderThatIsMissingOrEmptyIsNamed) {
  const fs::path d = testDir();
  const std::string base = writeQuadsWithShapes(d);
  MeshImportOptions o = mm();
  o.blendshapeDir = (d / "nowhere").string();
  EXPECT_NE(importError(base, o).find(o.blendshapeDir), std::string::npos);
  fs::create_directories(d / "empty");
  o.blendshapeDir = (d / "empty").string();
  EXPECT_NE(importError(base, o).find("no .obj"), std::string::npos);
}

// ---------------------------------------------------------------------------------------
// Subdivision

TEST(MeshImportSubdivision, CatmullClarkCubeLevelsAndCornerRule) {
  const fs::path d = testDir();
  const std::string obj = write(d / "cube.obj", cubeObj([](int) { return ""; }, true));
  for (int level = 1; level <= 2; ++level) {
    MeshImportOptions o = mm();
    o.subdivisionLevels = level;
    const ImportedAsset a = importMesh(obj, o);
    const MeshData& m = a.parts.at(0).mesh;
    EXPECT_EQ(m.indices.size() / 3, size_t(6 * 2) << (2 * level)) << "6 quads x 4^level, 2 triangles each";
    for (const glm::vec3& p : m.positions) EXPECT_LE(std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}), 1.0f);
    if (level == 1) {
      // Catmull-Clark at a valence-3 corner: (Q + 2R) / 3 with Q = (1/3)(1,1,1), R = (2/3)(1,1,1) -> 5/9
      EXPECT_GE(vertexAt(m, glm::vec3(5.0f / 9.0f), 1e-5f), 0);
      EXPECT_LT(vertexAt(m, glm::vec3(1.0f), 1e-3f), 0);
    }
    for (size_t v = 0; v < m.positions.size(); ++v)
      EXPECT_GT(glm::dot(m.normals[v], glm::normalize(m.positions[v])), 0.8f);
  }
}

TEST(MeshImportSubdivision, BlendshapeDeltasAreRefinedWithTheSurface) {
  const fs::path d = testDir();
  write(d / "cube.obj", cubeObj([](int) { return ""; }, true));
  fs::create_directories(d / "shapes");
  // "up" moves every vertex by +1 in y: any subdivision weights (sum 1) keep that exactly.
  std::string up = cubeObj([](int) { return ""; }, true);
  std::string shifted;
  for (size_t a = 0, b; a < up.size(); a = b + 1) {
    b = up.find('\n', a);
    std::string line = up.substr(a, b - a);
    float x, y, z;
    if (std::sscanf(line.c_str(), "v %f %f %f", &x, &y, &z) == 3)
      line = "v " + std::to_string(x) + " " + std::to_string(y + 1) + " " + std::to_string(z);
    shifted += line + "\n";
  }
  write(d / "shapes" / "up.obj", shifted);
  MeshImportOptions o = mm();
  o.subdivisionLevels = 2;
  o.blendshapeDir = (d / "shapes").string();
  const ImportedAsset a = importMesh((d / "cube.obj").string(), o);
  const MeshData& m = a.parts.at(0).mesh;
  ASSERT_EQ(m.morphs.size(), 1u);
  EXPECT_EQ(m.morphs[0].indices.size(), m.positions.size());
  for (const glm::vec3& dp : m.morphs[0].deltaPositions) EXPECT_LT(glm::length(dp - glm::vec3(0, 1, 0)), 1e-5f);
}

// ---------------------------------------------------------------------------------------
// glTF

namespace {

std::string base64(const std::string& in) {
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

std::string pngBytes(const fs::path& d, int w, int h) {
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
std::string writeQuadGltf(const fs::path& d) {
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

}  // namespace

TEST(MeshImportGltf, PrimitivesMaterialsTexturesAndMorphTargets) {
  const fs::path d = testDir();
  const ImportedAsset a = importMesh(writeQuadGltf(d));
  EXPECT_EQ(a.units, MeshUnits::Metres);
  EXPECT_FALSE(a.unitsGuessed);
  ASSERT_EQ(partNames(a), (std::vector<std::string>{"Quad/matA", "Quad/matB"}));
  EXPECT_EQ(a.morphNames, (std::vector<std::string>{"dense", "sparse"}));
  const MeshData& A = part(a, "Quad/matA")->mesh;
  const MeshData& B = part(a, "Quad/matB")->mesh;
  // metres -> mm with the node's translation baked in; glTF's v runs down, ours up
  const int v1 = vertexAt(A, {100, 1000, 0}, 1e-3f);
  ASSERT_GE(v1, 0);
  EXPECT_LT(glm::length(A.uvs[size_t(v1)] - glm::vec2(1, 1)), 1e-6f);
  for (const glm::vec3& n : A.normals) EXPECT_LT(glm::length(n - glm::vec3(0, 0, 1)), 1e-6f) << "flat normals";
  // dense target: only vertex 1 (in part A) by 10 mm; sparse: only vertex 3 (in part B) by 2 mm
  std::vector<glm::vec3> p, n;
  applyMorphs(A, {1.0f, 1.0f}, p, n);
  for (size_t v = 0; v < p.size(); ++v)
    EXPECT_LT(glm::length(p[v] - A.positions[v] - (int(v) == v1 ? glm::vec3(0, 10, 0) : glm::vec3(0.0f))), 1e-4f);
  EXPECT_EQ(morph(A, 1), nullptr);
  const int v3 = vertexAt(B, {0, 1100, 0}, 1e-3f);
  ASSERT_NE(morph(B, 1), nullptr);
  EXPECT_EQ(morph(B, 1)->indices, std::vector<uint32_t>{uint32_t(v3)});
  EXPECT_LT(glm::length(morph(B, 1)->deltaPositions[0] - glm::vec3(2, 0, 0)), 1e-4f);
  EXPECT_EQ(morph(B, 0), nullptr);
  // materials: embedded PNG (buffer view and data URI) decoded, the external one missing
  const ImportedMaterial& ma = a.materials.at(0);
  EXPECT_EQ(ma.name, "matA");
  EXPECT_EQ(ma.baseColor, glm::vec3(1, 0, 0));
  ASSERT_NE(ma.baseColorTexture.image, nullptr);
  EXPECT_EQ(ma.baseColorTexture.image->width, 4);
  EXPECT_EQ(ma.baseColorTexture.image->height, 2);
  EXPECT_NEAR(ma.baseColorTexture.image->at(3, 1)[0], 1.0f, 1e-6f);
  ASSERT_NE(ma.normalTexture.image, nullptr);
  EXPECT_EQ(ma.normalTexture.image->width, 4);
  const TextureRef& missing = a.materials.at(1).baseColorTexture;
  EXPECT_EQ(missing.path, fs::absolute(d / "missing map.png").lexically_normal().string());
  EXPECT_TRUE(anyWarning(a, missing.path));
  std::string warning;
  const Image checker = loadTextureOrChecker(missing, warning);
  EXPECT_NE(warning.find(missing.path), std::string::npos) << warning;
  EXPECT_GT(checker.width, 0);
}

TEST(MeshImportGltf, NodeTransformsAreBakedAndMirrorsKeepTheWinding) {
  const fs::path d = testDir();
  GltfFile g;
  const int pos = g.accessor({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", 3);
  const int nrm = g.accessor({0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3", 3);
  g.j["meshes"] =
      json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}}}}})}}});
  const float s = std::sqrt(0.5f);
  g.j["nodes"] = json::array({{{"name", "parent"}, {"scale", {2, 2, 2}}, {"children", {1, 2}}},
                              {{"name", "turned"}, {"mesh", 0}, {"rotation", {0, s, 0, s}}},  // 90° about +y
                              {{"name", "mirrored"}, {"mesh", 0}, {"scale", {-1, 1, 1}}}});
  g.j["scenes"] = json::array({{{"nodes", {0}}}});
  const ImportedAsset a = importMesh(write(d / "t.gltf", g.text()));
  ASSERT_EQ(partNames(a), (std::vector<std::string>{"turned", "mirrored"}));
  const MeshData& t = part(a, "turned")->mesh;
  EXPECT_GE(vertexAt(t, {0, 0, -2000}, 1e-2f), 0) << "x -> -z, scaled by 2, in mm";
  for (const glm::vec3& n : t.normals) EXPECT_LT(glm::length(n - glm::vec3(1, 0, 0)), 1e-6f);
  const MeshData& m = part(a, "mirrored")->mesh;
  for (const glm::vec3& n : m.normals) EXPECT_LT(glm::length(n - glm::vec3(0, 0, 1)), 1e-6f);
  EXPECT_GT(glm::dot(faceNormal(m, 0), glm::vec3(0, 0, 1)), 0.99f) << "winding flipped with the mirror";
}

// ---------------------------------------------------------------------------------------
// writeGlb round trip

TEST(MeshExportGlb, RoundTripKeepsPartsMaterialsVerticesAndMorphs) {
  const fs::path d = testDir();
  MeshImportOptions o = mm();
  o.blendshapeDir = (d / "shapes").string();
  const ImportedAsset a = importMesh(writeQuadsWithShapes(d), o);
  const std::string glb = (d / "q.glb").string();
  writeGlb(a, glb);
  const ImportedAsset b = importMesh(glb);
  EXPECT_EQ(partNames(b), partNames(a));
  EXPECT_EQ(b.morphNames, a.morphNames);
  ASSERT_EQ(b.materials.size(), a.materials.size());
  for (size_t i = 0; i < a.materials.size(); ++i) {
    EXPECT_EQ(b.materials[i].name, a.materials[i].name);
    EXPECT_EQ(b.materials[i].baseColor, a.materials[i].baseColor);
  }
  for (size_t pi = 0; pi < a.parts.size(); ++pi) {
    const ImportedPart &pa = a.parts[pi], &pb = b.parts[pi];
    EXPECT_EQ(pb.materialName, pa.materialName);
    EXPECT_EQ(pb.material, pa.material);
    const MeshData &ma = pa.mesh, &mb = pb.mesh;
    ASSERT_EQ(mb.positions.size(), ma.positions.size());
    EXPECT_EQ(mb.indices, ma.indices);
    // float precision: mm -> m -> mm is a relative error of a few 1e-7
    for (size_t v = 0; v < ma.positions.size(); ++v) {
      EXPECT_LT(glm::length(mb.positions[v] - ma.positions[v]), 1e-4f);
      EXPECT_LT(glm::length(mb.normals[v] - ma.normals[v]), 1e-6f);
      EXPECT_LT(glm::length(mb.uvs[v] - ma.uvs[v]), 1e-6f);
      EXPECT_LT(glm::length(glm::vec3(mb.tangents[v] - ma.tangents[v])), 1e-5f);
    }
    ASSERT_EQ(mb.morphs.size(), ma.morphs.size()) << pa.name;
    for (size_t k = 0; k < ma.morphs.size(); ++k) {
      EXPECT_EQ(mb.morphs[k].target, ma.morphs[k].target);
      EXPECT_EQ(mb.morphs[k].indices, ma.morphs[k].indices);
      for (size_t i = 0; i < ma.morphs[k].indices.size(); ++i) {
        EXPECT_LT(glm::length(mb.morphs[k].deltaPositions[i] - ma.morphs[k].deltaPositions[i]), 1e-4f);
        EXPECT_LT(glm::length(mb.morphs[k].deltaNormals[i] - ma.morphs[k].deltaNormals[i]), 1e-6f);
      }
    }
  }
  // morph targets are sparse accessors in the file (or no data at all for parts they miss)
  const std::string bytes = readBytes(glb);
  EXPECT_NE(bytes.find("\"sparse\""), std::string::npos);
  EXPECT_NE(bytes.find("\"targetNames\""), std::string::npos);
}

// ---------------------------------------------------------------------------------------
// The shipped head

TEST(MeshImportIct, ShippedHeadLoadsWithItsPartsAndBlendshapes) {
  const fs::path glb = fs::path(EYETOOTH_SOURCE_DIR) / "assets/ict-facekit/ict-head.glb";
  ASSERT_TRUE(fs::exists(glb)) << "run scripts/pack-ict-head.sh";
  EXPECT_LT(fs::file_size(glb), size_t(8) << 20) << "sparse deltas: a few MB";
  const ImportedAsset a = importMesh(glb.string());
  const std::vector<std::string> list = partNames(a);
  const std::set<std::string> names(list.begin(), list.end());
  EXPECT_EQ(names, (std::set<std::string>{"M_Face", "M_BackHead", "M_GumsTongue", "M_Teeth", "M_ScleraLeft",
                                          "M_IrisLeft", "M_ScleraRight", "M_IrisRight", "M_LacrimalFluid", "M_EyeBlend",
                                          "M_EyeOcclusion", "M_EyeLashes"}));
  ASSERT_EQ(a.morphNames.size(), 17u);
  EXPECT_EQ(a.morphNames.front(), "eyeBlink_L");
  int jaw = -1;
  for (size_t i = 0; i < a.morphNames.size(); ++i)
    if (a.morphNames[i] == "jawOpen") jaw = int(i);
  ASSERT_GE(jaw, 0);
  EXPECT_NEAR(a.extentInFileUnits * 1000.0, 338.1, 1.0) << "the head in mm (33.8 cm source)";
  const MeshData& face = part(a, "M_Face")->mesh;
  const MorphTarget* open = morph(face, jaw);
  ASSERT_NE(open, nullptr);
  float lowest = 0.0f;
  for (const glm::vec3& dp : open->deltaPositions) lowest = std::min(lowest, dp.y);
  EXPECT_LT(lowest, -5.0f) << "the jaw drops by more than 5 mm";
  EXPECT_LT(open->indices.size(), face.positions.size());
  for (size_t v = 0; v < face.normals.size(); ++v) EXPECT_NEAR(glm::length(face.normals[v]), 1.0f, 1e-5f);
}

// ---------------------------------------------------------------------------------------
// Warnings that are not errors: degenerate triangles, empty groups, textures

TEST(MeshImportWarnings, DegenerateTrianglesAndEmptyGroupsAreDroppedWithAWarning) {
  const fs::path d = testDir();
  const std::string obj =
      write(d / "deg.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\ng empty\ng line\nf 1 2 3\ng real\nf 1 2 4\nf 1 3 2\n");
  const ImportedAsset a = importMesh(obj, mm());
  EXPECT_EQ(partNames(a), std::vector<std::string>{"real"});
  EXPECT_EQ(a.parts[0].mesh.indices.size(), 3u);
  EXPECT_TRUE(anyWarning(a, "dropped 2 degenerate")) << ::testing::PrintToString(a.warnings);
  EXPECT_TRUE(anyWarning(a, "group 'empty' has no faces")) << ::testing::PrintToString(a.warnings);
  EXPECT_TRUE(anyWarning(a, "part 'line' has no triangles left")) << ::testing::PrintToString(a.warnings);
}

TEST(MeshImportTextures, MissingAndUnacceptedTexturesGiveACheckerAndAWarning) {
  const fs::path d = testDir();
  write(d / "good.png", pngBytes(d, 4, 2));
  write(d / "png_named.jpg", pngBytes(d, 3, 3));
  write(d / "bitmap.png", std::string("BM") + std::string(60, '\x01'));
  write(d / "text.exr", "just some text\n");
  const std::map<std::string, std::pair<int, std::string>> cases = {
      {"good.png", {4, ""}},
      {"png_named.jpg", {3, ""}},
      {"missing.png", {256, "not found"}},
      {"bitmap.png", {256, "not a PNG, JPEG, EXR or HDR"}},
      {"text.exr", {256, "not a PNG, JPEG, EXR or HDR"}}};
  for (const auto& [file, expect] : cases) {
    TextureRef ref;
    ref.path = (d / file).string();
    std::string warning;
    const Image img = loadTextureOrChecker(ref, warning);
    EXPECT_EQ(img.width, expect.first) << file;
    if (expect.second.empty()) {
      EXPECT_EQ(warning, "") << file;
    } else {
      EXPECT_NE(warning.find(ref.path), std::string::npos) << warning;
      EXPECT_NE(warning.find(expect.second), std::string::npos) << warning;
      EXPECT_EQ(img.at(0, 0)[0], 1.0f) << "magenta";
      EXPECT_EQ(img.at(0, 0)[1], 0.0f) << "magenta";
    }
  }
}

// ---------------------------------------------------------------------------------------
// Bad input: a MeshImportError naming the file, never a crash

struct BadMesh {
  const char* name;
  const char* file;
  std::function<std::string(const fs::path&)> contents;  // nullptr: the file is not created
  const char* message;                                   // expected substring
  size_t maxTriangles = kMaxMeshTriangles;
};

void PrintTo(const BadMesh& c, std::ostream* os) { *os << c.name; }

class BadMeshInput : public ::testing::TestWithParam<BadMesh> {};

TEST_P(BadMeshInput, IsAMeshImportErrorNamingTheFile) {
  const BadMesh& c = GetParam();
  const fs::path d = testDir();
  const fs::path p = d / c.file;
  if (c.contents) write(p, c.contents(d));
  MeshImportOptions o;
  o.maxTriangles = c.maxTriangles;
  const std::string e = importError(p.string(), o);
  EXPECT_NE(e.find("'" + p.string() + "'"), std::string::npos) << e;
  EXPECT_NE(e.find(c.message), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << "one line: " << e;
}

namespace {

const char* kTri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

std::string quadGltfWith(const fs::path& d, const std::function<void(json&)>& edit) {
  json j = json::parse(readBytes(writeQuadGltf(d)));
  edit(j);
  return j.dump();
}

}  // namespace

INSTANTIATE_TEST_SUITE_P(
    Corpus, BadMeshInput,
    ::testing::Values(
        BadMesh{"missing", "nope.obj", nullptr, "no such file"},
        BadMesh{"missing_glb", "nope.glb", nullptr, "no such file"},
        BadMesh{"unknown_extension", "head.stl", [](auto&) { return std::string(kTri) + "f 1 2 3\n"; },
                "unknown mesh file extension '.stl'"},
        BadMesh{"png_named_obj", "image.obj", [](const fs::path& d) { return pngBytes(d, 2, 2); }, "binary data"},
        BadMesh{"png_named_glb", "image.glb", [](const fs::path& d) { return pngBytes(d, 2, 2); }, "not a binary glTF"},
        BadMesh{"png_named_gltf", "image.gltf", [](const fs::path& d) { return pngBytes(d, 2, 2); }, "binary data"},
        BadMesh{"empty_obj", "empty.obj", [](auto&) { return std::string(); }, "no faces"},
        BadMesh{"empty_glb", "empty.glb", [](auto&) { return std::string(); }, "not a binary glTF"},
        BadMesh{"text_not_obj", "words.obj", [](auto&) { return std::string("hello, this is not a mesh\n"); },
                "no faces"},
        BadMesh{"vertices_only", "points.obj", [](auto&) { return std::string(kTri); }, "no faces"},
        BadMesh{"vertex_index_out_of_range", "oor.obj", [](auto&) { return std::string(kTri) + "f 1 2 9\n"; },
                "refers to vertex 9, but the file has 3"},
        BadMesh{"negative_index_out_of_range", "neg.obj", [](auto&) { return std::string(kTri) + "f -7 1 2\n"; },
                "refers to vertex"},
        BadMesh{"normal_index_out_of_range", "nrm.obj",
                [](auto&) { return std::string(kTri) + "vn 0 0 1\nf 1//1 2//1 3//4\n"; },
                "refers to normal 4, but the file has 1"},
        BadMesh{"uv_index_out_of_range", "uv.obj", [](auto&) { return std::string(kTri) + "vt 0 0\nf 1/1 2/2 3/1\n"; },
                "refers to texture coordinate 2"},
        BadMesh{"zero_index", "zero.obj", [](auto&) { return std::string(kTri) + "f 0 1 2\n"; }, "not a valid OBJ"},
        BadMesh{"inf_position", "inf.obj",
                [](auto&) { return std::string("v 1e999 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"); },
                "vertex 1 is not a finite number"},
        BadMesh{"nan_position", "nan.obj", [](auto&) { return std::string("v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n"); },
                "vertex 2 is not a finite number"},
        BadMesh{"nan_normal", "nann.obj", [](auto&) { return std::string(kTri) + "vn 0 -inf 1\nf 1//1 2//1 3//1\n"; },
                "normal 1 is not a finite number"},
        BadMesh{"too_many_triangles", "big.obj", [](auto&) { return std::string(kTri) + "v 1 1 0\nf 1 2 4 3\n"; },
                "2 triangles, more than the limit of 1", 1},
        BadMesh{"xz_not_xz", "plain.obj.xz", [](auto&) { return std::string(kTri) + "f 1 2 3\n"; },
                "not valid xz data"},
        BadMesh{"xz_truncated", "cut.obj.xz",
                [](auto&) {
                  const std::string z = xz(std::string(kTri) + "f 1 2 3\n");
                  return z.substr(0, z.size() / 2);
                },
                "not valid xz data"},
        BadMesh{"gltf_invalid_json", "bad.gltf", [](auto&) { return std::string("{\"asset\": {\"version\": \"2.0\""); },
                "not a valid glTF"},
        BadMesh{"gltf_missing_bin", "nobin.gltf",
                [](auto&) {
                  return std::string(R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":12,"uri":"gone.bin"}]})");
                },
                "not a valid glTF"},
        BadMesh{"gltf_view_past_buffer", "view.gltf",
                [](const fs::path& d) {
                  return quadGltfWith(d, [](json& j) { j["bufferViews"][0]["byteLength"] = 100000; });
                },
                "reaches past the end of buffer"},
        BadMesh{"gltf_accessor_past_view", "acc.gltf",
                [](const fs::path& d) { return quadGltfWith(d, [](json& j) { j["accessors"][0]["count"] = 40; }); },
                "reads past the end of buffer view"},
        BadMesh{"gltf_index_out_of_range", "idx.gltf",
                [](auto&) {
                  GltfFile g;
                  const int pos = g.accessor({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", 3);
                  const int idx = g.indices({0, 1, 7});
                  g.j["meshes"] = json::array(
                      {{{"primitives", json::array({{{"attributes", {{"POSITION", pos}}}, {"indices", idx}}})}}});
                  g.j["nodes"] = json::array({{{"mesh", 0}}});
                  return g.text();
                },
                "index 7 at position 2 is out of range (3 vertices)"},
        BadMesh{"gltf_missing_accessor", "noacc.gltf",
                [](const fs::path& d) {
                  return quadGltfWith(d,
                                      [](json& j) { j["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 99; });
                },
                "accessor 99 does not exist"},
        BadMesh{"gltf_sparse_index_out_of_range", "sparse.gltf",
                [](const fs::path& d) { return quadGltfWith(d, [](json& j) { j["accessors"][5]["count"] = 2; }); },
                "sparse index 3 out of range"},
        BadMesh{"gltf_nan_position", "nan.gltf",
                [](const fs::path& d) {
                  GltfFile g;
                  const int pos = g.accessor({0, 0, 0, std::nanf(""), 0, 0, 0, 1, 0}, "VEC3", 3);
                  g.j["meshes"] = json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", pos}}}}})}}});
                  g.j["nodes"] = json::array({{{"mesh", 0}}});
                  return g.text();
                },
                "not a finite number"},
        BadMesh{"gltf_too_many_triangles", "many.gltf", [](const fs::path& d) { return quadGltfWith(d, [](json&) {}); },
                "more than the limit of 1", 1}));

TEST(BadMeshInputSpecial, ADirectoryIsNamed) {
  const fs::path d = testDir();
  fs::create_directories(d / "folder.obj");
  const std::string e = importError((d / "folder.obj").string());
  EXPECT_NE(e.find("'" + (d / "folder.obj").string() + "': is a directory"), std::string::npos) << e;
}

TEST(BadMeshInputSpecial, AnUnreadableFileIsNamed) {
  const fs::path d = testDir();
  const std::string locked = write(d / "locked.obj", std::string(kTri) + "f 1 2 3\n");
  fs::permissions(locked, fs::perms::none);
  if (geteuid() == 0) GTEST_SKIP() << "root reads files without permission bits";
  const std::string e = importError(locked);
  EXPECT_NE(e.find("'" + locked + "': cannot read"), std::string::npos) << e;
}

TEST(BadMeshInputSpecial, TruncatedAndCorruptedFilesNeverCrash) {
  const fs::path d = testDir();
  MeshImportOptions o = mm();
  o.blendshapeDir = (d / "shapes").string();
  const std::string obj = writeQuadsWithShapes(d);
  writeGlb(importMesh(obj, o), (d / "q.glb").string());
  const std::string gltf = writeQuadGltf(d);
  uint32_t h = 12345;
  auto rnd = [&] { return h = h * 1664525u + 1013904223u; };
  size_t loaded = 0, refused = 0;
  for (const std::string& src : {(d / "q.glb").string(), gltf, obj}) {
    const std::string bytes = readBytes(src);
    const std::string ext = fs::path(src).extension().string();
    for (int i = 0; i < 400; ++i) {
      std::string b = bytes;
      if (i < 100) {
        b.resize(size_t(i) * b.size() / 100);  // truncated
      } else {
        for (int k = 0; k < 1 + i % 4; ++k) b[rnd() % b.size()] = char(rnd() >> 24);  // corrupted bytes
      }
      const std::string p = write(d / ("fuzz" + ext), b);
      try {
        importMesh(p);
        ++loaded;
      } catch (const MeshImportError& e) {
        EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
        ++refused;
      }
    }
  }
  EXPECT_GT(refused, 100u);
  EXPECT_GT(loaded, 0u);
}
