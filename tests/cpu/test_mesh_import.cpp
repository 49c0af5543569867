// Mesh import (render/core/mesh_import.h): OBJ + MTL and glTF files the tests write
// themselves (tests/cpu/mesh_import_files.h), the shipped ICT head and the glb writer's round
// trip. Bad input: test_mesh_import_bad_input.cpp.
// [SECTION] index: OBJ parts and welding · normals and tangents · units · OBJ blendshape
// folders · subdivision · glTF · writeGlb round trip · the shipped head · warnings and textures.
#include <gtest/gtest.h>

#include "tests/cpu/mesh_import_files.h"

using namespace eyetooth;
using namespace eyetooth::test;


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
