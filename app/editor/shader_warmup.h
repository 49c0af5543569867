// The editor's first start on a GL driver (issue 14: the window never freezes over 100 ms).
//
// Mesa's llvmpipe compiles each program's variant at its first draw in a new state, on the
// thread that draws: the default look's first frames held UI frames of 0.9 and 2.5 s on a
// first start (empty Mesa cache). The editor runs `eyetooth warm` (app/cmd_warm.cpp) instead,
// in two child processes (the look at rest, its interaction frames: one core each), which
// draw the same frames into Mesa's disk cache; the viewport draws nothing until they end (the
// window stays responsive, "compiling shaders..." on it), and its frames then load the
// variants from the cache in milliseconds. A stamp in eyetoothCacheDir("programs") names what
// was warmed (the GL renderer and version, the executable, every shader's text, Mesa's cache
// folder), so a later start with the same ones skips it. Only for the software rasterizers that
// compile at draw time (llvmpipe, softpipe: a hardware driver compiles at link time); the
// children run on the same one (LIBGL_ALWAYS_SOFTWARE, surfaceless EGL) and refuse to warm
// another. A child that fails or outlives kWarmupTimeoutS is not fatal: the editor draws as
// before, compiling on its UI thread. The stamp is written once the children ended by
// themselves, whatever their exit code (a look they cannot load would fail the same way at every
// start), not when they were killed or could not start.
#pragma once
#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace eyetooth {
class Look;
class ShaderSources;
}

namespace eyetooth::editor {

inline constexpr double kWarmupTimeoutS = 120.0;

// Mesa's shader cache folder as Mesa 22.3 picks it ($MESA_SHADER_CACHE_DIR, else
// $MESA_GLSL_CACHE_DIR, else $XDG_CACHE_HOME, else $HOME/.cache, else the user's home from the
// password database's /.cache, then /mesa_shader_cache); "" when Mesa keeps none (nothing would
// be kept: no warm-up): MESA_SHADER_CACHE_DISABLE (or MESA_GLSL_CACHE_DISABLE) on, or a folder
// variable set but empty.
std::string mesaShaderCacheDir();
// Whether that folder holds any of Mesa's entries (its two-letter folders). Mesa makes the folder
// and its index as soon as a GL context exists: asked before the editor's, a stamp that outlived
// a cleared cache is known for what it is.
bool mesaShaderCacheHasEntries();
// Whether a warm-up helps this GL renderer: a software rasterizer compiling at draw time, with
// Mesa's disk cache on.
bool shaderWarmupHelps(const std::string& glRenderer);

// The stamp file for this GL (its renderer and version strings), this executable, these shader
// sources and Mesa's cache folder: eyetoothCacheDir("programs")/warm-<key>.txt; "" without a
// cache folder.
std::string shaderWarmupStampPath(const std::string& glRenderer, const std::string& glVersion,
                                  const ShaderSources& sources);

class ShaderWarmup {
public:
  enum class State { NotStarted, Running, Done, Failed, Skipped };
  ShaderWarmup() = default;
  ~ShaderWarmup();  // children still running are killed (and reaped)
  ShaderWarmup(const ShaderWarmup&) = delete;
  ShaderWarmup& operator=(const ShaderWarmup&) = delete;

  // Runs `commands` (an argv each; argv[0] the path executed), their output in `logPath` (this
  // start's only; "": discarded), with `extraEnv` ("NAME=value") added to this process's
  // environment and no other open file than those, unless `stamp` exists (Skipped) or is ""
  // (no cache: Skipped, nothing to remember it by). Once; later calls do nothing. A command that
  // cannot start: Failed at once (error()).
  void start(const std::vector<std::vector<std::string>>& commands, const std::string& stamp,
             const std::string& logPath, const std::vector<std::string>& extraEnv = {});
  // Reaps what ended (never blocks): Running until every child exited; then Done (each exited
  // 0) or Failed (error() says which and how), the stamp written either way unless a child was
  // stopped from outside (SIGKILL, SIGTERM, SIGINT, SIGHUP). Past `timeoutS` the children are
  // killed: Failed, no stamp.
  State poll(double timeoutS = kWarmupTimeoutS);
  bool running() { return poll() == State::Running; }
  State state() const { return state_; }
  const std::string& error() const { return error_; }
  double elapsedS() const;  // since start()
  std::vector<pid_t> pids() const;  // the children started (tests, diagnostics)

private:
  void killAll();
  struct Child {
    pid_t pid = -1;
    std::string name;     // argv joined, for error()
    bool reaped = false;  // waitpid returned it (or lost: not ours any more)
    bool lost = false;
    int status = 0;       // waitpid's, once reaped
  };
  void writeStamp();
  std::vector<Child> children_;
  std::string stamp_, error_;
  State state_ = State::NotStarted;
  std::chrono::steady_clock::time_point started_{};
};

// The commands the editor runs: this executable's (/proc/self/exe) `warm` for the look in
// `presetPath` at a viewport of w×h on `glRenderer` only, ending with this process, once for the
// look at rest and once for its interaction frames. `programRecords` (none, or one path per
// command): each child also writes the keys of the programs it built there (`warm
// --program-record`), for an editor without a record of its own (a first start) to build them
// ahead of its first frame instead of in its steps (70 ms before the first draw of one).
std::vector<std::vector<std::string>> warmupCommands(const std::string& presetPath, int w, int h,
                                                     const std::string& glRenderer,
                                                     const std::vector<std::string>& programRecords = {});
// readProgramRecords (render/gl/shader_program.h) of the children's records, then the files
// removed.
std::vector<std::string> takeProgramRecords(const std::vector<std::string>& paths, size_t max);

// The stamp of a bake's warm-up beside the first start's `stamp` (warm-KEY.txt) for the baked
// parts' shaders (`shaders`, e.g. "skin+teeth"): warm-KEY-bake-skin+teeth.txt; "" for "".
std::string bakeWarmupStamp(const std::string& stamp, const std::string& shaders);
// Removes `stamp` and the bakes' stamps beside it (a cleared Mesa cache: all of them are stale).
void dropWarmupStamps(const std::string& stamp);
// Saves `look` as `name` in the stamp's folder, taken canonical so that the preset's paths,
// rebased to that folder, name the same files when the cache is reached through a symbolic
// link; returns the file's path. Throws what savePresetFile throws.
std::string saveWarmupLook(const std::string& stamp, const std::string& name, const Look& look);
// What the children's environment adds: the software rasterizer the editor draws with.
std::vector<std::string> warmupEnvironment();

}  // namespace eyetooth::editor
