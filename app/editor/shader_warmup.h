// The editor's first start on a GL driver (issue 14: the window never freezes over 100 ms).
//
// Mesa's llvmpipe compiles each program's variant at its first draw in a new state, on the
// thread that draws: the default look's first frames held UI frames of 0.9 and 2.5 s on a
// first start (empty Mesa cache). The editor runs `eyetooth warm` (app/cmd_warm.cpp) instead,
// in two child processes (the look at rest, its interaction frames: one core each), which
// draw the same frames into Mesa's disk cache; the viewport draws nothing until they end (the
// window stays responsive, "compiling shaders..." on it), and its frames then load the
// variants from the cache in milliseconds. A stamp in eyetoothCacheDir("programs") names what
// was warmed (the GL renderer and version, the executable, every shader's text), so a later
// start with the same ones skips it. A child that fails or outlives kWarmupTimeoutS is not
// fatal: the editor draws as before, compiling on its UI thread, and writes no stamp.
#pragma once
#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace eyetooth {
class ShaderSources;
}

namespace eyetooth::editor {

inline constexpr double kWarmupTimeoutS = 120.0;

// The stamp file for this GL (its renderer and version strings), this executable and these
// shader sources: eyetoothCacheDir("programs")/warm-<key>.txt; "" without a cache folder.
std::string shaderWarmupStampPath(const std::string& glRenderer, const std::string& glVersion,
                                  const ShaderSources& sources);

class ShaderWarmup {
public:
  enum class State { NotStarted, Running, Done, Failed, Skipped };
  ShaderWarmup() = default;
  ~ShaderWarmup();  // children still running are killed (and reaped)
  ShaderWarmup(const ShaderWarmup&) = delete;
  ShaderWarmup& operator=(const ShaderWarmup&) = delete;

  // Runs `commands` (an argv each; argv[0] a path), their output appended to `logPath`
  // ("": discarded), unless `stamp` exists (Skipped) or is "" (no cache: Skipped, nothing to
  // remember it by). Once; later calls do nothing. A command that cannot start: Failed.
  void start(const std::vector<std::vector<std::string>>& commands, const std::string& stamp,
             const std::string& logPath);
  // Reaps what ended (never blocks): Running until every child exited; then Done (each exited
  // 0: the stamp written) or Failed (error() says which and how). Past `timeoutS` the children
  // are killed: Failed.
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
    std::string name;  // argv joined, for error()
    int status = -1;   // waitpid's, once reaped
  };
  std::vector<Child> children_;
  std::string stamp_, error_;
  State state_ = State::NotStarted;
  std::chrono::steady_clock::time_point started_{};
};

// The commands the editor runs: this executable's `warm` for the look in `presetPath` at a
// viewport of w×h, once for the look at rest and once for its interaction frames.
std::vector<std::vector<std::string>> warmupCommands(const std::string& exe, const std::string& presetPath, int w,
                                                     int h);

}  // namespace eyetooth::editor
