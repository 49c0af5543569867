// The turntable exporter's GL side: the PBO readback ring, and the step()/cancel() API the
// editor's export dialog uses (tests/cli/test_turntable.sh covers the command line).
#include <Imath/half.h>
#include <unistd.h>

#include <filesystem>

#include "app/export/turntable_exporter.h"
#include "render/gl/async_readback.h"
#include "render/core/atomic_file.h"
#include "render/core/preset.h"
#include "tests/gl_test.h"

namespace fs = std::filesystem;

namespace eyetooth::test {
namespace {

class ExportGl : public GlTest {};

// Values a half holds exactly (below 512 in steps of 0.25), so no tolerance is needed.
float texel(int frame, int i) { return float(frame * 64) + float(i % 64) * 0.25f; }

TEST_F(ExportGl, ReadbackRingReturnsFramesInOrderWithTheirPixels) {
  const int w = 7, h = 3;  // odd width: GL_PACK_ALIGNMENT must be 1
  Texture2D tex(GL_RGBA16F, w, h);
  AsyncReadback ring(2);
  std::vector<Imath::half> data(size_t(w) * h * 4);
  auto upload = [&](int frame) {
    for (size_t i = 0; i < data.size(); ++i) data[i] = Imath::half(texel(frame, int(i)));
    glTextureSubImage2D(tex.id(), 0, 0, 0, w, h, GL_RGBA, GL_HALF_FLOAT, data.data());
  };
  const std::vector<ReadbackSource> src = {{tex.id(), GL_RGBA, GL_FLOAT, w, h, 16},
                                           {tex.id(), GL_RGBA, GL_HALF_FLOAT, w, h, 8}};
  int collected = 0;
  std::vector<std::vector<unsigned char>> spare;  // the last frame's buffers, filled again
  for (int frame = 0; frame < 5; ++frame) {
    if (ring.full()) {
      const std::vector<const unsigned char*> reused = {spare.empty() ? nullptr : spare[0].data(),
                                                         spare.empty() ? nullptr : spare[1].data()};
      ReadbackFrame f = ring.collect(std::move(spare));
      EXPECT_EQ(f.tag, collected);
      if (reused[0]) {
        EXPECT_EQ(f.data.at(0).data(), reused[0]) << "the given buffer was not reused";
        EXPECT_EQ(f.data.at(1).data(), reused[1]);
      }
      ASSERT_EQ(f.data.size(), 2u);
      const float* px = reinterpret_cast<const float*>(f.data[0].data());
      const auto* hx = reinterpret_cast<const uint16_t*>(f.data[1].data());
      for (int i = 0; i < w * h * 4; ++i) {
        ASSERT_EQ(px[i], texel(int(f.tag), i)) << "frame " << f.tag << " value " << i;
        Imath::half v;
        v.setBits(hx[i]);
        ASSERT_EQ(float(v), texel(int(f.tag), i));
      }
      ++collected;
      spare = std::move(f.data);
    }
    upload(frame);  // overwrites the texture: the ring must already hold the earlier frames
    ring.submit(frame, src);
  }
  EXPECT_EQ(ring.inFlight(), 2);
  while (!ring.empty()) EXPECT_EQ(ring.collect().tag, collected++);
  EXPECT_EQ(collected, 5);
  EXPECT_THROW(ring.collect(), std::logic_error);
}

struct TempDir {
  fs::path path;
  TempDir() {
    std::string t = (fs::temp_directory_path() / "eyetooth-export-XXXXXX").string();
    EXPECT_NE(mkdtemp(t.data()), nullptr);
    path = t;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// The reference sphere, lit by light0 only, camera at (0,0,4): cheap, and independent of
// the table's defaults (which frame the face assets).
Look sphereLook() {
  Look look;
  look.setI(P::scene_model, 0);
  look.setV3(P::camera_position, glm::vec3(0, 0, 4));
  look.setV3(P::camera_target, glm::vec3(0));
  look.setI(P::env_enabled, 0);  // no prefilter: keeps the test fast
  return look;
}

TurntableSettings smallTurn(const fs::path& dir, const std::string& tag, bool async) {
  TurntableSettings s;
  s.width = 32;
  s.height = 24;
  s.frames = 4;
  s.range = {1, 4};
  s.turn = TurnTarget::Light;  // the sphere looks the same at every model angle
  s.async = async;
  s.outputs = {(dir / (tag + "_#.exr")).string(), (dir / (tag + "_#.png")).string()};
  return s;
}

TEST_F(ExportGl, AsyncAndSyncPathsWriteTheSameBytes) {
  TempDir dir;
  Renderer renderer(shaders());
  const Look look = sphereLook();
  for (bool async : {true, false}) {
    TurntableExporter ex(renderer, look, smallTurn(dir.path, async ? "a" : "s", async));
    ASSERT_EQ(ex.run(nullptr, nullptr), "");
    EXPECT_EQ(ex.progress().written, 4);
  }
  for (int f = 1; f <= 4; ++f)
    for (const char* ext : {".exr", ".png"}) {
      const std::string a = (dir.path / ("a_" + std::to_string(f) + ext)).string();
      const std::string s = (dir.path / ("s_" + std::to_string(f) + ext)).string();
      EXPECT_EQ(readFile(a), readFile(s)) << a;
    }
}

TEST_F(ExportGl, StepAndCancelForTheEditor) {
  TempDir dir;
  Renderer renderer(shaders());
  const Look look = sphereLook();
  TurntableExporter ex(renderer, look, smallTurn(dir.path, "c", true));
  ASSERT_EQ(ex.checkOutputs(), "");
  ASSERT_EQ(ex.prepare(), "");
  int calls = 0;
  ex.setProgressCallback([&](const ExportProgress& p) {
    ++calls;
    EXPECT_LE(p.done, p.total);
  });
  ASSERT_TRUE(ex.step());  // frame 1 rendered (in flight)
  ex.cancel();
  while (ex.step()) {
  }
  EXPECT_TRUE(ex.cancelled());
  EXPECT_EQ(ex.progress().written, 1) << "the frame in flight is finished, nothing new is started";
  EXPECT_EQ(calls, 1);
  EXPECT_TRUE(fs::exists(dir.path / "c_1.exr"));
  EXPECT_FALSE(fs::exists(dir.path / "c_2.exr"));
  TurntableExporter::ManifestInfo info;
  info.status = "interrupted";
  ex.writeManifest(info);
  EXPECT_TRUE(fs::exists(dir.path / "c.manifest.json"));
  for (auto& e : fs::directory_iterator(dir.path))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

// The editor renders its viewport with one Renderer while the export dialog steps another in
// the same context: an export frame in between must not change the viewport's next frame.
TEST_F(ExportGl, AnExportDoesNotDisturbAnotherRenderer) {
  TempDir dir;
  Look look;
  ASSERT_EQ(applyOverride("scene.model=eyes", look), "");
  ASSERT_EQ(applyOverride("eye.texture_size=256", look), "");
  Renderer viewport(shaders());
  viewport.updatePupil(look, -1);
  viewport.render(look, 80, 60);
  const Image before = viewport.readDisplay();
  Renderer exportRenderer(shaders());
  TurntableExporter ex(exportRenderer, look, smallTurn(dir.path, "v", true));
  ASSERT_EQ(ex.checkOutputs(), "");
  ASSERT_EQ(ex.prepare(), "");
  ASSERT_TRUE(ex.step());
  viewport.render(look, 80, 60);
  EXPECT_EQ(viewport.readDisplay().pixels, before.pixels);
  ex.cancel();
  while (ex.step()) {
  }
}

}  // namespace
}  // namespace eyetooth::test
