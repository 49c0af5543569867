// Helpers the file-handling tests share: a temporary folder removed at the end of the test, and
// the message of what a call throws.
#pragma once
#include <unistd.h>

#include <filesystem>
#include <string>

namespace eyetooth::testing {

// A fresh folder under the system's temporary directory, named "eyetooth-PREFIX-PID-N" (unique
// within the process too), removed with everything in it when the test ends.
struct TempDir {
  std::filesystem::path dir;
  explicit TempDir(const std::string& prefix) {
    static int counter = 0;
    dir = std::filesystem::temp_directory_path() /
          ("eyetooth-" + prefix + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::create_directories(dir);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string operator/(const std::string& name) const { return (dir / name).string(); }
};

// The message of what `f` throws ("" when it does not).
template <class F>
std::string thrown(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace eyetooth::testing
