#include "app/editor/shader_warmup.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "render/core/atomic_file.h"
#include "render/core/cache_dir.h"
#include "render/core/fnv.h"
#include "render/gl/shader_source.h"

extern char** environ;

namespace eyetooth::editor {

namespace {

std::string describe(int status) {
  if (WIFEXITED(status)) return "exited " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return "was killed by signal " + std::to_string(WTERMSIG(status));
  return "ended with status " + std::to_string(status);
}

}  // namespace

std::string shaderWarmupStampPath(const std::string& glRenderer, const std::string& glVersion,
                                  const ShaderSources& sources) {
  const std::string dir = eyetoothCacheDir("programs");
  if (dir.empty()) return "";
  uint64_t h = fnv1a64(glRenderer);
  h = fnv1a64(std::string_view("\0", 1), h);
  h = fnv1a64(glVersion, h);
  // The executable: another build may set up other state (formats, samplers) for the same text.
  struct stat st {};
  if (stat("/proc/self/exe", &st) == 0) {
    const std::string id = "|" + std::to_string(st.st_size) + "|" + std::to_string(st.st_mtime);
    h = fnv1a64(id, h);
  }
  // Every shader's text as the programs read it (a shader folder's files, else the embedded ones).
  for (size_t i = 0; i < kEmbeddedShaderCount; ++i) {
    const std::string path(kEmbeddedShaders[i].path);
    h = fnv1a64(path, h);
    if (const auto text = sources.read(path)) h = fnv1a64(*text, h);
  }
  return dir + "/warm-" + hex16(h) + ".txt";
}

std::vector<std::vector<std::string>> warmupCommands(const std::string& exe, const std::string& presetPath, int w,
                                                     int h) {
  const std::string size = std::to_string(w) + "x" + std::to_string(h);
  std::vector<std::vector<std::string>> out;
  for (const char* frames : {"full", "interaction"})
    out.push_back({exe, "warm", "--preset", presetPath, "--size", size, "--frames", frames, "--verbose"});
  return out;
}

ShaderWarmup::~ShaderWarmup() { killAll(); }

void ShaderWarmup::killAll() {
  for (Child& c : children_)
    if (c.pid > 0 && c.status < 0) {
      kill(c.pid, SIGKILL);
      int status = 0;
      while (waitpid(c.pid, &status, 0) < 0 && errno == EINTR) {
      }
      c.status = status;
    }
}

double ShaderWarmup::elapsedS() const {
  if (state_ == State::NotStarted) return 0.0;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
}

std::vector<pid_t> ShaderWarmup::pids() const {
  std::vector<pid_t> out;
  for (const Child& c : children_) out.push_back(c.pid);
  return out;
}

void ShaderWarmup::start(const std::vector<std::vector<std::string>>& commands, const std::string& stamp,
                         const std::string& logPath) {
  if (state_ != State::NotStarted) return;
  started_ = std::chrono::steady_clock::now();
  std::error_code ec;
  if (stamp.empty() || std::filesystem::exists(stamp, ec) || commands.empty()) {
    state_ = State::Skipped;
    return;
  }
  stamp_ = stamp;
  const std::string log = logPath.empty() ? "/dev/null" : logPath;
  if (!logPath.empty()) {  // this start's output only
    std::filesystem::create_directories(std::filesystem::path(logPath).parent_path(), ec);
    const int fd = open(logPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd >= 0) close(fd);
  }
  state_ = State::Running;
  for (const auto& argv : commands) {
    Child c;
    for (const std::string& a : argv) c.name += (c.name.empty() ? "" : " ") + a;
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    const int rc = argv.empty() ? EINVAL : posix_spawn(&c.pid, args[0], &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) {
      error_ = "cannot start " + c.name + ": " + std::strerror(rc);
      state_ = State::Failed;
      killAll();
      return;
    }
    // Below the UI thread, as the editor's other long workers (worker_priority.h).
    setpriority(PRIO_PROCESS, id_t(c.pid), 5);
    children_.push_back(c);
  }
}

ShaderWarmup::State ShaderWarmup::poll(double timeoutS) {
  if (state_ != State::Running) return state_;
  bool anyRunning = false;
  for (Child& c : children_) {
    if (c.status >= 0) continue;
    int status = 0;
    const pid_t r = waitpid(c.pid, &status, WNOHANG);
    if (r == c.pid) c.status = status;
    else if (r < 0 && errno != EINTR) c.status = 0x7f00;  // not ours any more (ECHILD): unknown
    else anyRunning = true;
  }
  if (anyRunning) {
    if (elapsedS() <= timeoutS) return state_;
    killAll();
    error_ = "took longer than " + std::to_string(int(timeoutS)) + " s: stopped";
    return state_ = State::Failed;
  }
  for (const Child& c : children_)
    if (!WIFEXITED(c.status) || WEXITSTATUS(c.status) != 0) {
      error_ = c.name + " " + describe(c.status);
      return state_ = State::Failed;
    }
  char text[64];
  std::snprintf(text, sizeof text, "warmed in %.1f s\n", elapsedS());
  try {
    writeFileAtomically(stamp_, text, std::strlen(text));
  } catch (const std::exception&) {
    // A cache: the next start warms again.
  }
  return state_ = State::Done;
}

}  // namespace eyetooth::editor
