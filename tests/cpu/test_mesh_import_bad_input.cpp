// Bad mesh input (render/core/mesh_import.h): every case is a MeshImportError naming the
// file in one line, never a crash: a corpus of malformed OBJ/MTL/glTF files, directories,
// unreadable files, and truncated and corrupted copies of good ones.
#include <gtest/gtest.h>

#include "tests/cpu/mesh_import_files.h"

using namespace eyetooth;
using namespace eyetooth::test;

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
