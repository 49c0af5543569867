#include "render/core/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace fs = std::filesystem;

namespace eyetooth {

namespace {

std::runtime_error failure(const std::string& path, const std::string& what, int err) {
  return std::runtime_error("'" + path + "': " + what + ": " + std::strerror(err));
}

// 6 characters of [0-9a-z], different for every call of the process (and across processes).
std::string randomSuffix() {
  static std::atomic<uint64_t> counter{0};
  uint64_t x = (uint64_t(::getpid()) << 32) ^ uint64_t(std::chrono::steady_clock::now().time_since_epoch().count()) ^
               (counter.fetch_add(1) * 0x9E3779B97F4A7C15ull);
  x ^= x >> 33;
  x *= 0xff51afd7ed558ccdull;
  x ^= x >> 33;
  std::string s(6, '0');
  for (char& c : s) {
    c = "0123456789abcdefghijklmnopqrstuvwxyz"[x % 36];
    x /= 36;
  }
  return s;
}

}  // namespace

AtomicFile::AtomicFile(const std::string& path) : path_(path) {
  const fs::path target(path);
  if (target.filename().empty()) throw std::runtime_error("'" + path + "': not a file name");
  const fs::path dir = target.parent_path();
  // O_EXCL | O_NOFOLLOW: a file or symlink someone placed at the name is never opened or
  // followed; another name is tried instead.
  for (int attempt = 0; attempt < 100; ++attempt) {
    const fs::path tmp = dir / ("." + target.filename().string() + ".tmp" + std::to_string(::getpid()) + "." +
                                randomSuffix());
    fd_ = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd_ >= 0) {
      temp_ = tmp.string();
      return;
    }
    if (errno != EEXIST) throw failure(path, "cannot write", errno);
  }
  throw std::runtime_error("'" + path + "': cannot create a temporary file beside it");
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_ && !temp_.empty()) ::unlink(temp_.c_str());
}

void AtomicFile::write(const void* data, size_t size) {
  const char* p = static_cast<const char*>(data);
  size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd_, p + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw failure(path_, "write failed", errno);
    done += size_t(n);
  }
}

void AtomicFile::commit() {
  if (::fsync(fd_) != 0) throw failure(path_, "flush failed", errno);
  const int closed = ::close(fd_);
  fd_ = -1;
  if (closed != 0) throw failure(path_, "flush failed", errno);
  if (::rename(temp_.c_str(), path_.c_str()) != 0) throw failure(path_, "cannot replace", errno);
  committed_ = true;
  // The rename itself reaches the disk with the folder's entry.
  const fs::path dir = fs::path(path_).parent_path();
  const int dfd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

void writeFileAtomically(const std::string& path, const void* data, size_t size) {
  AtomicFile f(path);
  f.write(data, size);
  f.commit();
}

void writeFileAtomically(const std::string& path, const std::string& contents) {
  writeFileAtomically(path, contents.data(), contents.size());
}

bool isAtomicTemporaryOf(const std::string& name, const std::set<std::string>& finalNames, long& pid) {
  // ".<final>.tmp<pid>.<6 random>" (AtomicFile) or ".<final>.tmp<pid>" (older versions).
  std::string rest = name;
  if (rest.size() > 7 && rest[rest.size() - 7] == '.') {
    const std::string suffix = rest.substr(rest.size() - 6);
    if (std::all_of(suffix.begin(), suffix.end(), [](char c) { return std::isdigit((unsigned char)c) || std::islower((unsigned char)c); }))
      rest.resize(rest.size() - 7);
  }
  const size_t tmp = rest.rfind(".tmp");
  if (rest.size() < 2 || rest[0] != '.' || tmp == std::string::npos || tmp < 2) return false;
  const std::string digits = rest.substr(tmp + 4);
  if (digits.empty() || digits.size() > 9 || !std::all_of(digits.begin(), digits.end(), ::isdigit)) return false;
  if (!finalNames.count(rest.substr(1, tmp - 1))) return false;
  pid = std::stol(digits);
  return true;
}

std::string regularFileError(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    return errno == ENOENT || errno == ENOTDIR ? "no such file" : std::string("cannot open: ") + std::strerror(errno);
  if (S_ISDIR(st.st_mode)) return "is a directory";
  if (!S_ISREG(st.st_mode)) return "is not a regular file (a FIFO, device or socket)";
  return "";
}

std::string readFile(const std::string& path, size_t maxBytes) {
  // O_NONBLOCK: opening a FIFO returns at once instead of waiting for a writer; fstat then
  // refuses it. Regular files ignore the flag.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
  if (fd < 0) {
    if (errno == ENOENT) throw std::runtime_error("'" + path + "': cannot open: no such file");
    throw std::runtime_error("'" + path + "': cannot open: " + std::strerror(errno));
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    const bool dir = S_ISDIR(st.st_mode);
    ::close(fd);
    throw std::runtime_error("'" + path + "' " + (dir ? "is a directory" : "is not a regular file (a FIFO, device or socket)"));
  }
  auto tooLarge = [&](const std::string& size) {
    ::close(fd);
    return std::runtime_error("'" + path + "': file is " + size + " bytes, over the limit of " + std::to_string(maxBytes));
  };
  if (size_t(st.st_size) > maxBytes) throw tooLarge(std::to_string(st.st_size));
  std::string out;
  out.resize(size_t(st.st_size));
  size_t done = 0;
  for (;;) {
    if (done == out.size()) {
      if (out.size() > maxBytes) throw tooLarge("more than " + std::to_string(maxBytes));
      out.resize(std::min(maxBytes + 1, std::max<size_t>(out.size() * 2, 4096)));  // the file grew
    }
    const ssize_t n = ::read(fd, &out[done], out.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const std::string err = std::strerror(errno);
      ::close(fd);
      throw std::runtime_error("'" + path + "': read failed: " + err);
    }
    if (n == 0) break;
    done += size_t(n);
  }
  ::close(fd);
  out.resize(done);
  return out;
}

}  // namespace eyetooth
