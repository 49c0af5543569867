#include "render/core/deflate.h"

#include <libdeflate.h>

#include <stdexcept>
#include <string>

namespace eyetooth {

libdeflate_compressor* deflateCompressorFor(int level, const char* what) {
  struct Cached {
    int level = -1;
    libdeflate_compressor* c = nullptr;
    ~Cached() {
      if (c) libdeflate_free_compressor(c);
    }
  };
  thread_local Cached cached;
  if (cached.level != level) {
    if (cached.c) libdeflate_free_compressor(cached.c);
    cached.c = libdeflate_alloc_compressor(level);
    cached.level = cached.c ? level : -1;
    if (!cached.c) throw std::runtime_error(std::string(what) + ": no compressor for level " + std::to_string(level));
  }
  return cached.c;
}

}  // namespace eyetooth
