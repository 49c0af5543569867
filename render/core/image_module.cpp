#include "render/core/image_module.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <stdexcept>

namespace fs = std::filesystem;

namespace eyetooth::imageio {

namespace {

constexpr const char* kModuleFile = "libeyetooth_oiio.so";

std::vector<std::string> candidates() {
  std::vector<std::string> c;
  if (const char* env = std::getenv("EYETOOTH_IMAGE_MODULE"); env && *env) return {env};  // that one only
  char exe[4096];
  const ssize_t n = ::readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n > 0) {
    exe[n] = '\0';
    const fs::path dir = fs::path(exe).parent_path();
    c.push_back((dir / kModuleFile).string());
    c.push_back((dir / ".." / "lib" / "eyetooth" / kModuleFile).string());
  }
#ifdef EYETOOTH_IMAGE_MODULE_BUILD_PATH
  c.push_back(EYETOOTH_IMAGE_MODULE_BUILD_PATH);  // the build tree (tests run from their own folder)
#endif
  return c;
}

struct Loaded {
  const ImageModule* module = nullptr;
  std::string error;
};

Loaded load() {
  Loaded r;
  std::string tried;
  for (const std::string& path : candidates()) {
    std::error_code ec;
    if (!fs::exists(path, ec)) {
      tried += (tried.empty() ? "" : ", ") + path;
      continue;
    }
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* e = ::dlerror();
      r.error = "'" + path + "': " + (e ? e : "dlopen failed");
      return r;
    }
    using Entry = const ImageModule* (*)();
    auto entry = reinterpret_cast<Entry>(::dlsym(handle, "eyetooth_image_module"));
    const ImageModule* m = entry ? entry() : nullptr;
    if (!m || m->version != kImageModuleVersion || !m->open || !m->encode8) {
      r.error = "'" + path + "' is not an eyetooth image module of version " + std::to_string(kImageModuleVersion);
      return r;
    }
    r.module = m;  // never dlclose'd: OIIO keeps threads and plugins alive until exit
    return r;
  }
  r.error = std::string(kModuleFile) + " not found (looked at " + tried + ")";
  return r;
}

}  // namespace

const ImageModule& imageModule(const char* neededFor) {
  static const Loaded loaded = load();
  if (!loaded.module)
    throw std::runtime_error(std::string("cannot load the image module (needed for ") + neededFor +
                             " images): " + loaded.error);
  return *loaded.module;
}


}  // namespace eyetooth::imageio
