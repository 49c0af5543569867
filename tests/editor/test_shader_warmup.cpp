// The editor's first-start shader warm-up (app/editor/shader_warmup.h): its child processes'
// life (started, reaped, failed, timed out, killed with the editor), its stamp (written only
// when every child succeeded; a stamp skips the next start) and the stamp's key (the GL driver,
// the shaders' text).
#include <gtest/gtest.h>

#include <signal.h>
#include <stdlib.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "app/editor/shader_warmup.h"
#include "render/gl/shader_source.h"

using namespace eyetooth;
using namespace eyetooth::editor;
namespace fs = std::filesystem;

namespace {

struct TempDir {
  fs::path path;
  TempDir() {
    std::string t = (fs::temp_directory_path() / "et_warmup_XXXXXX").string();
    path = mkdtemp(t.data());
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

std::string readAll(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Polls until the warm-up is no longer running (at most `limitS`).
ShaderWarmup::State waitFor(ShaderWarmup& w, double limitS = 20.0, double timeoutS = kWarmupTimeoutS) {
  const auto t0 = std::chrono::steady_clock::now();
  while (w.poll(timeoutS) == ShaderWarmup::State::Running &&
         std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < limitS)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return w.state();
}

bool processGone(pid_t pid) { return kill(pid, 0) != 0 && errno == ESRCH; }

}  // namespace

TEST(ShaderWarmup, ChildrenThatSucceedWriteTheStampAndTheirLog) {
  TempDir d;
  const fs::path stamp = d.path / "warm-x.txt", log = d.path / "warm.log";
  ShaderWarmup w;
  w.start({{"/bin/sh", "-c", "echo one"}, {"/bin/sh", "-c", "echo two >&2"}}, stamp.string(), log.string());
  EXPECT_EQ(w.pids().size(), 2u);
  EXPECT_FALSE(fs::exists(stamp)) << "no stamp before the children ended";
  EXPECT_EQ(waitFor(w), ShaderWarmup::State::Done) << w.error();
  EXPECT_EQ(readAll(stamp).rfind("warmed in ", 0), 0u);
  const std::string text = readAll(log);
  EXPECT_NE(text.find("one"), std::string::npos);
  EXPECT_NE(text.find("two"), std::string::npos) << "stderr goes to the log too";
  for (pid_t p : w.pids()) EXPECT_TRUE(processGone(p)) << "reaped";

  // The next start finds the stamp: nothing runs.
  ShaderWarmup again;
  again.start({{"/bin/sh", "-c", "echo three"}}, stamp.string(), log.string());
  EXPECT_EQ(again.state(), ShaderWarmup::State::Skipped);
  EXPECT_TRUE(again.pids().empty());
  EXPECT_FALSE(again.running());
  EXPECT_EQ(readAll(log).find("three"), std::string::npos);
}

TEST(ShaderWarmup, WithoutACacheFolderNothingRuns) {
  ShaderWarmup w;
  w.start({{"/bin/true"}}, "", "");
  EXPECT_EQ(w.state(), ShaderWarmup::State::Skipped);
  EXPECT_TRUE(w.pids().empty());
}

TEST(ShaderWarmup, AFailingChildFailsItAndWritesNoStamp) {
  TempDir d;
  const fs::path stamp = d.path / "warm-x.txt", log = d.path / "warm.log";
  {  // the log of an earlier start is replaced
    std::ofstream(log) << "stale\n";
  }
  ShaderWarmup w;
  w.start({{"/bin/true"}, {"/bin/sh", "-c", "echo broken; exit 3"}}, stamp.string(), log.string());
  EXPECT_EQ(waitFor(w), ShaderWarmup::State::Failed);
  EXPECT_NE(w.error().find("exited 3"), std::string::npos) << w.error();
  EXPECT_NE(w.error().find("/bin/sh -c"), std::string::npos) << "names the command: " << w.error();
  EXPECT_FALSE(fs::exists(stamp));
  EXPECT_EQ(readAll(log), "broken\n");
  // Once: a failed warm-up is not started again in the same session.
  w.start({{"/bin/true"}}, stamp.string(), log.string());
  EXPECT_EQ(w.state(), ShaderWarmup::State::Failed);
}

TEST(ShaderWarmup, ACommandThatCannotStartFails) {
  TempDir d;
  ShaderWarmup w;
  w.start({{(d.path / "no-such-program").string()}}, (d.path / "warm-x.txt").string(), "");
  EXPECT_EQ(waitFor(w), ShaderWarmup::State::Failed);
  EXPECT_FALSE(w.error().empty());
  EXPECT_FALSE(fs::exists(d.path / "warm-x.txt"));
}

TEST(ShaderWarmup, ChildrenPastTheTimeoutAreKilled) {
  TempDir d;
  ShaderWarmup w;
  w.start({{"/bin/true"}, {"/bin/sleep", "30"}}, (d.path / "warm-x.txt").string(), "");
  ASSERT_EQ(w.pids().size(), 2u);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(waitFor(w, 20.0, 0.3), ShaderWarmup::State::Failed);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 10.0);
  EXPECT_NE(w.error().find("took longer"), std::string::npos) << w.error();
  EXPECT_TRUE(processGone(w.pids()[1])) << "killed and reaped";
  EXPECT_FALSE(fs::exists(d.path / "warm-x.txt"));
}

TEST(ShaderWarmup, TheEditorsExitKillsChildrenStillRunning) {
  TempDir d;
  pid_t child = -1;
  const auto t0 = std::chrono::steady_clock::now();
  {
    ShaderWarmup w;
    w.start({{"/bin/sleep", "30"}}, (d.path / "warm-x.txt").string(), "");
    ASSERT_EQ(w.pids().size(), 1u);
    child = w.pids()[0];
    EXPECT_TRUE(w.running());
  }
  EXPECT_TRUE(processGone(child));
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 10.0) << "killed, not waited for";
  EXPECT_FALSE(fs::exists(d.path / "warm-x.txt"));
}

TEST(ShaderWarmup, TheStampIsKeyedByTheGlDriverAndTheShadersText) {
  TempDir cache, shaders;
  const char* old = std::getenv("EYETOOTH_CACHE_DIR");
  const std::string saved = old ? old : "";
  setenv("EYETOOTH_CACHE_DIR", cache.path.c_str(), 1);
  const ShaderSources embedded("");
  const std::string a = shaderWarmupStampPath("llvmpipe (LLVM 15.0.6, 256 bits)", "4.5 (Core Profile) Mesa 22.3.6", embedded);
  EXPECT_EQ(fs::path(a).parent_path(), cache.path / "programs");
  EXPECT_EQ(a, shaderWarmupStampPath("llvmpipe (LLVM 15.0.6, 256 bits)", "4.5 (Core Profile) Mesa 22.3.6", embedded));
  EXPECT_NE(a, shaderWarmupStampPath("NVIDIA H100/PCIe/SSE2", "4.5 (Core Profile) Mesa 22.3.6", embedded));
  EXPECT_NE(a, shaderWarmupStampPath("llvmpipe (LLVM 15.0.6, 256 bits)", "4.5 (Core Profile) Mesa 23.0.1", embedded));
  // A shader folder whose one file differs from the embedded copy (the rest read as embedded).
  ASSERT_GT(kEmbeddedShaderCount, 0u);
  const std::string name(kEmbeddedShaders[0].path);
  fs::create_directories((shaders.path / name).parent_path());
  std::ofstream(shaders.path / name) << kEmbeddedShaders[0].source << "\n// edited\n";
  EXPECT_NE(a, shaderWarmupStampPath("llvmpipe (LLVM 15.0.6, 256 bits)", "4.5 (Core Profile) Mesa 22.3.6",
                                     ShaderSources(shaders.path.string())));
  if (old) setenv("EYETOOTH_CACHE_DIR", saved.c_str(), 1);
  else unsetenv("EYETOOTH_CACHE_DIR");
}

TEST(ShaderWarmup, TheEditorRunsWarmForTheLookAtRestAndForItsInteractionFrames) {
  const auto c = warmupCommands("/opt/et/eyetooth", "/c/warm-look.json", 1152, 786);
  ASSERT_EQ(c.size(), 2u);
  const std::vector<std::string> full = {"/opt/et/eyetooth", "warm", "--preset", "/c/warm-look.json", "--size",
                                         "1152x786", "--frames", "full", "--verbose"};
  EXPECT_EQ(c[0], full);
  EXPECT_EQ(c[1].back(), "--verbose");
  EXPECT_EQ(c[1][7], "interaction");
}
