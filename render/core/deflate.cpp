#include "render/core/deflate.h"

#include <libdeflate.h>

#include <stdexcept>
#include <string>

namespace eyetooth {

libdeflate_compressor* deflateCompressorFor(int level, const char* what) {
  // One per level: a turntable's writer thread deflates the EXR at one level and the PNG at another.
  struct Cached {
    libdeflate_compressor* c[13] = {};
    ~Cached() {
      for (libdeflate_compressor* x : c)
        if (x) libdeflate_free_compressor(x);
    }
  };
  thread_local Cached cached;
  if (level < 0 || level > 12) throw std::runtime_error(std::string(what) + ": no deflate level " + std::to_string(level));
  libdeflate_compressor*& c = cached.c[level];
  if (!c) c = libdeflate_alloc_compressor(level);
  if (!c) throw std::runtime_error(std::string(what) + ": no compressor for level " + std::to_string(level));
  return c;
}

}  // namespace eyetooth
