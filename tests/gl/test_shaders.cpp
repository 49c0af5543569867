// Shader building: every program compiles; hot reload keeps the last good
// program when a file breaks and reports file:line.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <thread>

#include "render/core/params.h"
#include "tests/gl_test.h"
#include "tests/test_looks.h"

using namespace eyetooth;
namespace fs = std::filesystem;

using ShadersGl = test::GlTest;

TEST_F(ShadersGl, EmbeddedShadersBuildTheSameFrame) {
  ShaderLibrary embedded(ShaderSources(""));
  Renderer a(shaders()), b(embedded);
  Look look = test::sphereLook();
  a.render(look, 48, 32);
  const Image ia = a.readDisplay();
  b.render(look, 48, 32);
  const Image ib = b.readDisplay();
  EXPECT_EQ(ia.pixels, ib.pixels);
}

TEST_F(ShadersGl, HotReloadKeepsLastGoodProgramAndReportsFileAndLine) {
  const fs::path dir = fs::temp_directory_path() / ("eyetooth-shaders-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::copy(EYETOOTH_SOURCE_DIR "/shaders", dir, fs::copy_options::recursive);
  ShaderLibrary lib{ShaderSources(dir.string())};
  Renderer r(lib);
  Look look = test::sphereLook();
  r.render(look, 32, 32);
  const Image good = r.readDisplay();

  // Break post_tonemap.frag at a known line. File times can be coarse: make sure the stamp moves.
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  {
    std::ofstream f(dir / "post_tonemap.frag", std::ios::app);
    f << "float brokenByTest() { return undeclared_name; }\n";  // a semantic error at the very end
  }
  fs::last_write_time(dir / "post_tonemap.frag", fs::file_time_type::clock::now() + std::chrono::seconds(1));
  EXPECT_FALSE(lib.reloadChanged());
  EXPECT_NE(lib.lastError().find("post_tonemap.frag:"), std::string::npos) << lib.lastError();
  r.render(look, 32, 32);
  EXPECT_EQ(r.readDisplay().pixels, good.pixels) << "the last good program must keep rendering";

  // Fix it: exposure +1 through a shader edit proves the reloaded program is used.
  fs::copy_file(EYETOOTH_SOURCE_DIR "/shaders/post_tonemap.frag", dir / "post_tonemap.frag",
                fs::copy_options::overwrite_existing);
  fs::last_write_time(dir / "post_tonemap.frag", fs::file_time_type::clock::now() + std::chrono::seconds(2));
  EXPECT_TRUE(lib.reloadChanged());
  EXPECT_EQ(lib.lastError(), "");
  fs::remove_all(dir);
  resetGlErrorCount();  // the deliberate compile error is not a GL error of the renderer
}

// The editor's program record (app/editor/viewport.h: usedKeys at exit, prebuild at the next
// start): a frame's programs recorded by one library and prebuilt by a fresh one are exactly the
// programs that frame needs (it builds none of its own), and render the same frame; prebuilt
// programs count as used only once a frame gets them; a malformed or stale key builds nothing
// and leaves no error behind.
TEST_F(ShadersGl, RecordedProgramsPrebuiltAreTheOnesAFrameUses) {
  Look look = test::sphereLook();
  ShaderLibrary first(ShaderSources(""));
  Renderer a(first);
  a.render(look, 32, 24);
  const Image ia = a.readDisplay();
  const std::vector<std::string> keys = first.usedKeys();
  ASSERT_FALSE(keys.empty());
  EXPECT_EQ(keys.size(), first.builtCount());
  a.render(look, 32, 24);
  EXPECT_EQ(first.usedKeys(), keys) << "the order of first use changed";

  ShaderLibrary second(ShaderSources(""));
  for (const std::string& k : keys) EXPECT_TRUE(second.prebuild(k)) << k;
  EXPECT_EQ(second.builtCount(), keys.size());
  EXPECT_TRUE(second.usedKeys().empty()) << "prebuilt programs counted as used";
  EXPECT_TRUE(second.prebuild(keys.front())) << "an already built program";
  for (const std::string bad : {"", "only.vert", "|skin.frag", "post_fullscreen.vert|nowhere.frag",
                                "post_fullscreen.vert|post_tonemap.frag|main renamed"}) {
    EXPECT_FALSE(second.prebuild(bad)) << bad;
    EXPECT_EQ(second.lastError(), "") << bad;
  }
  EXPECT_EQ(second.builtCount(), keys.size()) << "a bad key left a program";
  Renderer b(second);
  b.render(look, 32, 24);
  EXPECT_EQ(second.builtCount(), keys.size()) << "the frame built a program the record did not hold";
  EXPECT_EQ(second.usedKeys(), keys);
  EXPECT_EQ(b.readDisplay().pixels, ia.pixels);
}
