#include "app/editor/shader_warmup.h"

#include <fcntl.h>
#include <pwd.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "render/core/atomic_file.h"
#include "render/core/cache_dir.h"
#include "render/core/fnv.h"
#include "render/core/preset.h"
#include "render/gl/shader_program.h"
#include "render/gl/shader_source.h"

extern char** environ;

namespace eyetooth::editor {

namespace {

std::string describe(const std::string& name, int status) {
  if (WIFEXITED(status)) return name + " exited " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return name + " was killed by signal " + std::to_string(WTERMSIG(status));
  return name + " ended with status " + std::to_string(status);
}

// Mesa's env_var_as_boolean: 1, true, y, yes (any case) are on.
bool envTrue(const char* name) {
  const char* v = std::getenv(name);
  if (!v) return false;
  std::string s(v);
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s == "1" || s == "true" || s == "y" || s == "yes";
}

}  // namespace

std::string mesaShaderCacheDir() {
  // As Mesa 22.3's disk_cache_generate_cache_dir: a folder variable that is set but empty turns
  // the cache off (its folder cannot be made), as the DISABLE ones do.
  if (envTrue("MESA_SHADER_CACHE_DISABLE") || (!std::getenv("MESA_SHADER_CACHE_DISABLE") && envTrue("MESA_GLSL_CACHE_DISABLE")))
    return "";
  const char* d = std::getenv("MESA_SHADER_CACHE_DIR");
  if (!d) d = std::getenv("MESA_GLSL_CACHE_DIR");
  std::string base;
  if (d) base = d;
  else if (const char* x = std::getenv("XDG_CACHE_HOME")) base = x;
  else if (const char* h = std::getenv("HOME"); h && *h) base = std::string(h) + "/.cache";
  else if (const passwd* pw = getpwuid(getuid()); pw && pw->pw_dir && *pw->pw_dir) base = std::string(pw->pw_dir) + "/.cache";
  return base.empty() ? "" : base + "/mesa_shader_cache";
}

bool mesaShaderCacheHasEntries() {
  const std::string dir = mesaShaderCacheDir();
  if (dir.empty()) return false;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_directory(ec)) return true;  // Mesa's entries live in two-letter folders; "index" is a file
  return false;
}

bool shaderWarmupHelps(const std::string& glRenderer) {
  const bool software = glRenderer.find("llvmpipe") != std::string::npos || glRenderer.find("softpipe") != std::string::npos;
  return software && !mesaShaderCacheDir().empty();
}

std::string shaderWarmupStampPath(const std::string& glRenderer, const std::string& glVersion,
                                  const ShaderSources& sources) {
  const std::string dir = eyetoothCacheDir("programs");
  if (dir.empty()) return "";
  uint64_t h = fnv1a64(glRenderer);
  h = fnv1a64(std::string_view("\0", 1), h);
  h = fnv1a64(glVersion, h);
  h = fnv1a64("|" + mesaShaderCacheDir(), h);
  // The executable: another build may set up other state (formats, samplers) for the same text.
  struct stat st {};
  if (stat("/proc/self/exe", &st) == 0) {
    const std::string id = "|" + std::to_string(st.st_size) + "|" + std::to_string(st.st_mtim.tv_sec) + "." +
                           std::to_string(st.st_mtim.tv_nsec);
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

std::vector<std::vector<std::string>> warmupCommands(const std::string& presetPath, int w, int h,
                                                     const std::string& glRenderer,
                                                     const std::vector<std::string>& programRecords) {
  const std::string size = std::to_string(w) + "x" + std::to_string(h);
  std::vector<std::vector<std::string>> out;
  for (const char* frames : {"full", "interaction"}) {
    out.push_back({"/proc/self/exe", "warm", "--preset", presetPath, "--size", size, "--frames", frames, "--gl",
                   "surfaceless", "--renderer", glRenderer, "--parent", std::to_string(getpid()), "--verbose"});
    if (out.size() <= programRecords.size()) {
      out.back().push_back("--program-record");
      out.back().push_back(programRecords[out.size() - 1]);
    }
  }
  return out;
}

std::vector<std::string> takeProgramRecords(const std::vector<std::string>& paths, size_t max) {
  std::vector<std::string> keys = readProgramRecords(paths, max);
  for (const std::string& path : paths) {
    std::error_code ec;
    std::filesystem::remove(path, ec);
  }
  return keys;
}

namespace {

// "warm-KEY" of ".../warm-KEY.txt"; "" for anything else.
std::string stampStem(const std::string& stamp) {
  if (stamp.size() < 4 || stamp.compare(stamp.size() - 4, 4, ".txt") != 0) return "";
  return stamp.substr(0, stamp.size() - 4);
}

}  // namespace

std::string bakeWarmupStamp(const std::string& stamp, const std::string& shaders) {
  const std::string stem = stampStem(stamp);
  return stem.empty() ? "" : stem + "-bake-" + shaders + ".txt";
}

void dropWarmupStamps(const std::string& stamp) {
  namespace fs = std::filesystem;
  const std::string stem = stampStem(stamp);
  if (stem.empty()) return;
  std::error_code ec;
  fs::remove(stamp, ec);
  const std::string bakes = fs::path(stem).filename().string() + "-bake-";
  for (fs::directory_iterator it(fs::path(stamp).parent_path(), ec), end; !ec && it != end; it.increment(ec))
    if (it->path().filename().string().rfind(bakes, 0) == 0) fs::remove(it->path(), ec);
}

std::string saveWarmupLook(const std::string& stamp, const std::string& name, const Look& look) {
  const std::filesystem::path dir = std::filesystem::weakly_canonical(std::filesystem::path(stamp).parent_path());
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  savePresetFile(path, look);
  return path;
}

std::vector<std::string> warmupEnvironment() { return {"LIBGL_ALWAYS_SOFTWARE=1"}; }

ShaderWarmup::~ShaderWarmup() { killAll(); }

void ShaderWarmup::killAll() {
  for (Child& c : children_)
    if (c.pid > 0 && !c.reaped) {
      kill(c.pid, SIGKILL);
      int status = 0;
      pid_t r;
      while ((r = waitpid(c.pid, &status, 0)) < 0 && errno == EINTR) {
      }
      c.reaped = true;
      c.lost = r != c.pid;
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
                         const std::string& logPath, const std::vector<std::string>& extraEnv) {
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
  // The environment: ours, `extraEnv` replacing a variable of the same name.
  std::vector<std::string> env;
  std::vector<std::string> extra;  // "NAME=value" only
  for (const std::string& x : extraEnv)
    if (const size_t eq = x.find('='); eq != std::string::npos && eq > 0) extra.push_back(x);
  for (char** e = environ; e && *e; ++e) {
    const std::string v = *e;
    bool replaced = false;
    for (const std::string& x : extra) {
      const size_t n = x.find('=') + 1;  // the name and its '='
      if (v.compare(0, n, x, 0, n) == 0) replaced = true;
    }
    if (!replaced) env.push_back(v);
  }
  env.insert(env.end(), extra.begin(), extra.end());
  // Children this process does not reap would be lost to it (waitpid: ECHILD): an ignored
  // SIGCHLD inherited from whoever started the editor is set back to the default.
  struct sigaction old {};
  if (sigaction(SIGCHLD, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) {
    struct sigaction dfl {};
    dfl.sa_handler = SIG_DFL;
    sigemptyset(&dfl.sa_mask);
    sigaction(SIGCHLD, &dfl, nullptr);
  }
  std::vector<char*> envp;
  for (std::string& v : env) envp.push_back(v.data());
  envp.push_back(nullptr);
  // Default signal dispositions and none blocked, whatever this process set up.
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none, all;
  sigemptyset(&none);
  sigfillset(&all);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &all);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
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
#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 34))
    // Nothing else this process holds open (files it inherited from whoever started it).
    posix_spawn_file_actions_addclosefrom_np(&actions, 3);
#endif
    const int rc = argv.empty() ? EINVAL : posix_spawn(&c.pid, args[0], &actions, &attr, args.data(), envp.data());
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) {
      error_ = "cannot start " + c.name + ": " + std::strerror(rc);
      state_ = State::Failed;
      killAll();
      break;
    }
    // Below the UI thread, as the editor's other long workers (worker_priority.h).
    errno = 0;  // relative to the process's main thread (a bake's worker runs at +10 itself)
    const int nice = getpriority(PRIO_PROCESS, id_t(getpid()));
    setpriority(PRIO_PROCESS, id_t(c.pid), std::min((errno ? 0 : nice) + 5, 19));
    children_.push_back(c);
  }
  posix_spawnattr_destroy(&attr);
}

void ShaderWarmup::writeStamp() {
  char text[64];
  std::snprintf(text, sizeof text, "warmed in %.1f s%s\n", elapsedS(), state_ == State::Done ? "" : " (failed)");
  try {
    writeFileAtomically(stamp_, text, std::strlen(text));
  } catch (const std::exception&) {
    // A cache: the next start warms again.
  }
}

ShaderWarmup::State ShaderWarmup::poll(double timeoutS) {
  if (state_ != State::Running) return state_;
  bool anyRunning = false;
  for (Child& c : children_) {
    if (c.reaped) continue;
    int status = 0;
    const pid_t r = waitpid(c.pid, &status, WNOHANG);
    if (r == c.pid) {
      c.reaped = true;
      c.status = status;
    } else if (r < 0 && errno != EINTR) {  // not ours any more (ECHILD)
      c.reaped = c.lost = true;
    } else {
      anyRunning = true;
    }
  }
  if (anyRunning) {
    if (elapsedS() <= timeoutS) return state_;
    killAll();
    error_ = "took longer than " + std::to_string(int(timeoutS)) + " s: stopped";
    return state_ = State::Failed;
  }
  state_ = State::Done;
  for (const Child& c : children_)
    if (c.lost) {
      error_ = "lost track of " + c.name;
      state_ = State::Failed;
      return state_;
    } else if (!WIFEXITED(c.status) || WEXITSTATUS(c.status) != 0) {
      error_ = describe(c.name, c.status);
      state_ = State::Failed;
    }
  // Ended by themselves, or crashed: at the next start they would do the same (a look they
  // cannot load, another GL, a compiler that crashes). Stopped from outside (killed, terminated,
  // interrupted, hung up: a shutdown, the OOM killer): they may not have finished, and run again.
  bool stopped = false;
  for (const Child& c : children_) {
    const int sig = WIFSIGNALED(c.status) ? WTERMSIG(c.status) : 0;
    stopped = stopped || sig == SIGKILL || sig == SIGTERM || sig == SIGINT || sig == SIGHUP;
  }
  if (!stopped) writeStamp();
  return state_;
}

}  // namespace eyetooth::editor
