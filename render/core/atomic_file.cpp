#include "render/core/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace eyetooth {

void writeFileAtomically(const std::string& path, const std::string& contents) {
  const fs::path target(path);
  const fs::path tmp = target.parent_path() / ("." + target.filename().string() + ".tmp" + std::to_string(getpid()));
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("'" + path + "': cannot write: " + std::strerror(errno));
  size_t done = 0;
  while (done < contents.size()) {
    ssize_t n = ::write(fd, contents.data() + done, contents.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string err = std::strerror(errno);
      ::close(fd);
      ::unlink(tmp.c_str());
      throw std::runtime_error("'" + path + "': write failed: " + err);
    }
    done += size_t(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const std::string err = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw std::runtime_error("'" + path + "': flush failed: " + err);
  }
  if (::rename(tmp.c_str(), target.c_str()) != 0) {
    const std::string err = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw std::runtime_error("'" + path + "': cannot replace: " + err);
  }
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
