#include "render/core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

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

std::string readFile(const std::string& path, size_t maxBytes) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw std::runtime_error("'" + path + "' is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("'" + path + "': cannot open: " + std::strerror(errno));
  const auto size = fs::file_size(path, ec);
  if (!ec && size > maxBytes)
    throw std::runtime_error("'" + path + "': file is " + std::to_string(size) + " bytes, over the limit of " +
                             std::to_string(maxBytes));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace eyetooth
