// The editor's first-start shader warm-up (app/editor/shader_warmup.h): its child processes'
// life (started, reaped, failed, timed out, killed with the editor; their environment and open
// files), its stamp (written once the children ended by themselves, not when killed; a stamp
// skips the next start), the stamp's key (the GL driver, the shaders' text, Mesa's cache) and
// which renderers it is for.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "app/editor/bake_job.h"
#include "app/editor/shader_warmup.h"
#include "render/gl/shader_program.h"
#include "render/core/preset.h"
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

// Sets (or, with nullptr, unsets) an environment variable for a scope, then puts it back: an
// early return of an ASSERT leaves nothing changed for the other tests of the binary.
struct EnvGuard {
  std::string name, old;
  bool had = false;
  EnvGuard(const char* n, const char* value) : name(n) {
    if (const char* o = std::getenv(n)) old = o, had = true;
    if (value) setenv(n, value, 1);
    else unsetenv(n);
  }
  ~EnvGuard() {
    if (had) setenv(name.c_str(), old.c_str(), 1);
    else unsetenv(name.c_str());
  }
};

// Closes a descriptor at the end of a scope.
struct FdGuard {
  int fd;
  ~FdGuard() {
    if (fd >= 0) close(fd);
  }
};

}  // namespace

TEST(ShaderWarmup, ChildrenThatSucceedWriteTheStampAndTheirLog) {
  TempDir d;
  const fs::path stamp = d.path / "warm-x.txt", log = d.path / "warm.log";
  ShaderWarmup w;
  w.start({{"/bin/sh", "-c", "echo one; sleep 0.3"}, {"/bin/sh", "-c", "echo two >&2"}}, stamp.string(), log.string());
  EXPECT_EQ(w.pids().size(), 2u);
  EXPECT_EQ(w.poll(), ShaderWarmup::State::Running);
  EXPECT_FALSE(fs::exists(stamp)) << "no stamp while a child runs";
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

TEST(ShaderWarmup, ChildrenGetTheExtraEnvironmentAndNoOtherOpenFile) {
  TempDir d;
  const fs::path log = d.path / "warm.log";
  EnvGuard a("ET_WARMUP_TEST", "old"), b("ET_WARMUP_TEST_X", "keep");
  const FdGuard fd{open("/dev/null", O_RDONLY)};  // inherited by exec unless the spawn closes it
  ASSERT_GE(fd.fd, 0);
  ASSERT_EQ(dup2(fd.fd, 57), 57);
  const FdGuard fd57{57};
  ShaderWarmup w;
  w.start({{"/bin/sh", "-c",
            "echo \"env=$ET_WARMUP_TEST x=$ET_WARMUP_TEST_X copies=$(env | grep -c '^ET_WARMUP_TEST=')\"; "
            "ls /proc/$$/fd | tr '\\n' ' '"}},
          (d.path / "s.txt").string(), log.string(), {"ET_WARMUP_TEST=new", "NO_EQUALS_SIGN"});
  EXPECT_EQ(waitFor(w), ShaderWarmup::State::Done) << w.error();
  const std::string text = readAll(log);
  EXPECT_NE(text.find("env=new x=keep copies=1\n"), std::string::npos)
      << "the variable replaced, not added twice; a longer name kept; an entry without '=' ignored: " << text;
  EXPECT_EQ(text.find(" 57 "), std::string::npos) << "an inherited descriptor reached the child: " << text;
}

TEST(ShaderWarmup, WithoutACacheFolderNothingRuns) {
  ShaderWarmup w;
  w.start({{"/bin/true"}}, "", "");
  EXPECT_EQ(w.state(), ShaderWarmup::State::Skipped);
  EXPECT_TRUE(w.pids().empty());
}

TEST(ShaderWarmup, AChildThatFailsFailsItButItIsNotRetried) {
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
  // It ended by itself: the next start would fail the same way, so it does not run again.
  EXPECT_NE(readAll(stamp).find("(failed)"), std::string::npos);
  EXPECT_EQ(readAll(log), "broken\n");
  // Once: a failed warm-up is not started again in the same session.
  w.start({{"/bin/true"}}, stamp.string(), log.string());
  EXPECT_EQ(w.state(), ShaderWarmup::State::Failed);
}

TEST(ShaderWarmup, AChildStoppedFromOutsideWritesNoStampACrashedOneDoes) {
  TempDir d;
  ShaderWarmup w;
  w.start({{"/bin/true"}, {"/bin/sh", "-c", "kill -9 $$"}}, (d.path / "warm-x.txt").string(), "");
  EXPECT_EQ(waitFor(w), ShaderWarmup::State::Failed);
  EXPECT_NE(w.error().find("killed by signal 9"), std::string::npos) << w.error();
  EXPECT_FALSE(fs::exists(d.path / "warm-x.txt")) << "stopped from outside: it may run again";
  // A crash is the child's own end: it would crash the same way at the next start.
  ShaderWarmup crash;
  crash.start({{"/bin/sh", "-c", "kill -SEGV $$"}}, (d.path / "warm-y.txt").string(), "");
  EXPECT_EQ(waitFor(crash), ShaderWarmup::State::Failed);
  EXPECT_NE(crash.error().find("killed by signal 11"), std::string::npos) << crash.error();
  EXPECT_TRUE(fs::exists(d.path / "warm-y.txt"));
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
  EnvGuard c("EYETOOTH_CACHE_DIR", cache.path.c_str()), m("MESA_SHADER_CACHE_DIR", "/tmp/et-mesa"),
      off("MESA_SHADER_CACHE_DISABLE", nullptr);
  const ShaderSources embedded("");
  const std::string a = shaderWarmupStampPath("llvmpipe (LLVM 15.0.6, 256 bits)", "4.5 (Core Profile) Mesa 22.3.6", embedded);
  EXPECT_EQ(fs::path(a).parent_path(), cache.path / "programs");
  EXPECT_EQ(a, shaderWarmupStampPath("llvmpipe (LLVM 15.0.6, 256 bits)", "4.5 (Core Profile) Mesa 22.3.6", embedded));
  EXPECT_NE(a, shaderWarmupStampPath("NVIDIA H100/PCIe/SSE2", "4.5 (Core Profile) Mesa 22.3.6", embedded));
  EXPECT_NE(a, shaderWarmupStampPath("llvmpipe (LLVM 15.0.6, 256 bits)", "4.5 (Core Profile) Mesa 23.0.1", embedded));
  {  // Mesa's cache folder (another cache holds other variants)
    EnvGuard other("MESA_SHADER_CACHE_DIR", (cache.path / "other-mesa").c_str());
    EXPECT_NE(a, shaderWarmupStampPath("llvmpipe (LLVM 15.0.6, 256 bits)", "4.5 (Core Profile) Mesa 22.3.6", embedded));
  }
  // A shader folder whose one file differs from the embedded copy (the rest read as embedded).
  ASSERT_GT(kEmbeddedShaderCount, 0u);
  const std::string name(kEmbeddedShaders[0].path);
  fs::create_directories((shaders.path / name).parent_path());
  std::ofstream(shaders.path / name) << kEmbeddedShaders[0].source << "\n// edited\n";
  EXPECT_NE(a, shaderWarmupStampPath("llvmpipe (LLVM 15.0.6, 256 bits)", "4.5 (Core Profile) Mesa 22.3.6",
                                     ShaderSources(shaders.path.string())));
}

TEST(ShaderWarmup, TheEditorRunsWarmForTheLookAtRestAndForItsInteractionFramesOnItsOwnRenderer) {
  const auto c = warmupCommands("/c/warm-look.json", 1152, 786, "llvmpipe (LLVM 15.0.6, 256 bits)");
  ASSERT_EQ(c.size(), 2u);
  const std::vector<std::string> full = {"/proc/self/exe", "warm", "--preset", "/c/warm-look.json", "--size", "1152x786",
                                         "--frames", "full", "--gl", "surfaceless", "--renderer",
                                         "llvmpipe (LLVM 15.0.6, 256 bits)", "--parent", std::to_string(getpid()),
                                         "--verbose"};
  EXPECT_EQ(c[0], full);
  EXPECT_EQ(c[1][7], "interaction");
  EXPECT_EQ(warmupEnvironment(), std::vector<std::string>{"LIBGL_ALWAYS_SOFTWARE=1"});
}

// A first start (no record of the last session's programs): each child also records the
// programs it built, which the editor builds ahead of its first frame (viewport.cpp).
TEST(ShaderWarmup, AFirstStartsChildrenRecordTheirProgramsForTheEditorToBuildAhead) {
  const auto c = warmupCommands("/c/warm-look.json", 64, 48, "llvmpipe", {"/c/full.txt", "/c/moving.txt"});
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(std::vector<std::string>(c[0].end() - 2, c[0].end()), (std::vector<std::string>{"--program-record", "/c/full.txt"}));
  EXPECT_EQ(std::vector<std::string>(c[1].end() - 2, c[1].end()), (std::vector<std::string>{"--program-record", "/c/moving.txt"}));
  EXPECT_EQ(c[1][7], "interaction");
  for (const auto& cmd : warmupCommands("/c/warm-look.json", 64, 48, "llvmpipe"))
    EXPECT_EQ(std::count(cmd.begin(), cmd.end(), "--program-record"), 0);

  // Both records' keys in order, each once, blank and overlong lines left out, at most `max`;
  // the files are gone after, a missing one is nothing.
  TempDir t;
  const std::string a = (t.path / "a.txt").string(), b = (t.path / "b.txt").string();
  std::ofstream(a) << "surface.vert|skin.frag\n\nshadow_caster.vert|shadow_caster.frag\n";
  std::ofstream(b) << "surface.vert|skin.frag\n" << std::string(1001, 'x') << "\npost_fullscreen.vert|post_ao.frag\n";
  const std::vector<std::string> keys = takeProgramRecords({a, (t.path / "missing.txt").string(), b}, 10);
  EXPECT_EQ(keys, (std::vector<std::string>{"surface.vert|skin.frag", "shadow_caster.vert|shadow_caster.frag",
                                            "post_fullscreen.vert|post_ao.frag"}));
  EXPECT_FALSE(fs::exists(a));
  EXPECT_FALSE(fs::exists(b));
  std::ofstream(a) << "1\n2\n3\n";
  EXPECT_EQ(takeProgramRecords({a}, 2), (std::vector<std::string>{"1", "2"}));
  // Not a regular file, or too big to be a record: nothing (read as the editor's own record is).
  fs::create_directories(t.path / "dir.txt");
  std::ofstream(b) << std::string(kMaxProgramRecordBytes, 'k') << "\nkey\n";
  EXPECT_TRUE(readProgramRecords({(t.path / "dir.txt").string(), b}, 10).empty());
  std::ofstream(a) << "key\n";
  EXPECT_EQ(readProgramRecords({a}, 10), std::vector<std::string>{"key"});
  EXPECT_TRUE(fs::exists(a)) << "reading a record removed it";
}

TEST(ShaderWarmup, OnlySoftwareRasterizersWithMesasCacheOnAreWarmed) {
  EnvGuard dir("MESA_SHADER_CACHE_DIR", "/tmp/et-mesa"), glsl("MESA_GLSL_CACHE_DIR", nullptr),
      off("MESA_SHADER_CACHE_DISABLE", nullptr), glslOff("MESA_GLSL_CACHE_DISABLE", nullptr);
  EXPECT_EQ(mesaShaderCacheDir(), "/tmp/et-mesa/mesa_shader_cache");
  EXPECT_TRUE(shaderWarmupHelps("llvmpipe (LLVM 15.0.6, 256 bits)"));
  EXPECT_TRUE(shaderWarmupHelps("softpipe"));
  EXPECT_FALSE(shaderWarmupHelps("NVIDIA H100 80GB HBM3/PCIe/SSE2"));
  EXPECT_FALSE(shaderWarmupHelps("AMD Radeon RX 7900 XTX (radeonsi, navi31, LLVM 15.0.6, DRM 3.49, 6.1.0)"));
  // Mesa's booleans (env_var_as_boolean) and its ways of keeping no cache.
  for (const char* on : {"true", "TRUE", "1", "y", "Yes"}) {
    EnvGuard disable("MESA_SHADER_CACHE_DISABLE", on);
    EXPECT_EQ(mesaShaderCacheDir(), "") << on;
    EXPECT_FALSE(shaderWarmupHelps("llvmpipe (LLVM 15.0.6, 256 bits)")) << "nothing would be kept: " << on;
  }
  {
    EnvGuard disable("MESA_SHADER_CACHE_DISABLE", "false");
    EXPECT_EQ(mesaShaderCacheDir(), "/tmp/et-mesa/mesa_shader_cache");
  }
  {
    EnvGuard empty("MESA_SHADER_CACHE_DIR", "");
    EXPECT_EQ(mesaShaderCacheDir(), "") << "a folder variable set but empty: Mesa cannot make it, keeps none";
  }
  {
    EnvGuard unset("MESA_SHADER_CACHE_DIR", nullptr), old("MESA_GLSL_CACHE_DIR", "/tmp/et-glsl");
    EXPECT_EQ(mesaShaderCacheDir(), "/tmp/et-glsl/mesa_shader_cache") << "the deprecated name still counts";
  }
  {
    EnvGuard unset("MESA_SHADER_CACHE_DIR", nullptr), xdg("XDG_CACHE_HOME", "/tmp/et-xdg");
    EXPECT_EQ(mesaShaderCacheDir(), "/tmp/et-xdg/mesa_shader_cache");
  }
}

TEST(ShaderWarmup, MesasCacheHasEntriesOnlyWithItsEntryFolders) {
  TempDir d;
  EnvGuard dir("MESA_SHADER_CACHE_DIR", d.path.c_str()), off("MESA_SHADER_CACHE_DISABLE", nullptr);
  EXPECT_FALSE(mesaShaderCacheHasEntries()) << "no folder yet";
  fs::create_directories(d.path / "mesa_shader_cache");
  std::ofstream(d.path / "mesa_shader_cache" / "index") << "x";  // what a GL context makes at once
  EXPECT_FALSE(mesaShaderCacheHasEntries());
  fs::create_directories(d.path / "mesa_shader_cache" / "3f");
  EXPECT_TRUE(mesaShaderCacheHasEntries());
}

TEST(ShaderWarmup, ABakesWarmUpHasAStampOfItsOwnBesideTheFirstStarts) {
  EXPECT_EQ(bakeWarmupStamp("/c/programs/warm-0123456789abcdef.txt", "skin+teeth"),
            "/c/programs/warm-0123456789abcdef-bake-skin+teeth.txt");
  EXPECT_EQ(bakeWarmupStamp("", "skin"), "") << "no first-start stamp (a hardware GL, --no-shader-warmup): none";
  EXPECT_EQ(bakeWarmupStamp("/c/programs/warm", "skin"), "");
}

TEST(ShaderWarmup, AStaleStampGoesWithItsBakesStampsOnly) {
  TempDir d;
  const fs::path stamp = d.path / "warm-aaaa.txt";
  for (const char* f : {"warm-aaaa.txt", "warm-aaaa-bake-skin.txt", "warm-aaaa-bake-skin+teeth.txt", "warm-bbbb.txt",
                        "warm-bbbb-bake-skin.txt", "warm-look.json", "editor.txt"})
    std::ofstream(d.path / f) << "x";
  dropWarmupStamps(stamp.string());
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(d.path)) left.push_back(e.path().filename().string());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"editor.txt", "warm-bbbb-bake-skin.txt", "warm-bbbb.txt", "warm-look.json"}))
      << "another build's stamps and the other files stay";
}

TEST(ShaderWarmup, TheSavedLookNamesTheSameFilesThroughALinkedCacheFolder) {
  TempDir d;
  const fs::path real = d.path / "real" / "cache" / "programs", link = d.path / "link";
  fs::create_directories(real);
  fs::create_directory_symlink(d.path / "real" / "cache", link);
  fs::create_directories(d.path / "heads");
  std::ofstream(d.path / "heads" / "head.obj") << "v 0 0 0\n";
  Look look;  // a mesh path relative to the look's folder: the save rebases it to the cache's
  ASSERT_EQ(applyOverride("scene.mesh=head.obj", look), "");
  look.baseDir = (d.path / "heads").string();
  const std::string preset = saveWarmupLook((link / "programs" / "warm-aaaa.txt").string(), "warm-look.json", look);
  EXPECT_EQ(fs::path(preset), real / "warm-look.json") << "the canonical folder";
  Look loaded;
  loadPresetFile(preset, loaded);
  const std::string mesh = resolveLookPath(loaded, loaded.path(P::scene_mesh));
  std::error_code ec;
  EXPECT_TRUE(fs::equivalent(mesh, d.path / "heads" / "head.obj", ec)) << loaded.path(P::scene_mesh) << " -> " << mesh;
}
