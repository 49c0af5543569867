#include "render/core/cache_dir.h"

#include <cstdlib>

namespace eyetooth {

std::string eyetoothCacheDir(const std::string& sub) {
  if (const char* e = std::getenv("EYETOOTH_CACHE_DIR"); e && *e) return std::string(e) + "/" + sub;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return std::string(x) + "/eyetooth/" + sub;
  if (const char* h = std::getenv("HOME"); h && *h) return std::string(h) + "/.cache/eyetooth/" + sub;
  return "";
}

}  // namespace eyetooth
