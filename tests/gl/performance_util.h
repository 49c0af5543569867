// What the performance tests share (test_performance.cpp, test_frame_steps.cpp,
// test_background_loading.cpp): a fresh cache folder, a small look that uses every cache, a
// rendered frame's linear image, the editor's renderer options, and exact image equality.
#pragma once
#include <gtest/gtest.h>

#include <stdlib.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "render/core/params.h"
#include "tests/gl_test.h"

namespace eyetooth::perftest {
namespace fs = std::filesystem;

// Points EYETOOTH_CACHE_DIR at a fresh, empty folder for the test's lifetime.
class TempCacheDir {
public:
  TempCacheDir() {
    std::string t = (fs::temp_directory_path() / "eyetooth-cache-test-XXXXXX").string();
    if (!mkdtemp(t.data())) throw std::runtime_error("mkdtemp failed");
    dir_ = t;
    if (const char* old = std::getenv("EYETOOTH_CACHE_DIR")) old_ = old, hadOld_ = true;
    setenv("EYETOOTH_CACHE_DIR", dir_.c_str(), 1);
  }
  ~TempCacheDir() {
    if (hadOld_) setenv("EYETOOTH_CACHE_DIR", old_.c_str(), 1);
    else unsetenv("EYETOOTH_CACHE_DIR");
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  const std::string& dir() const { return dir_; }

private:
  std::string dir_, old_;
  bool hadOld_ = false;
};

// The generated eyes under the studio with shadows, AO and textures: every cache in play, small and fast.
inline Look eyesLook() {
  Look look;
  look.setI(P::scene_model, 1);  // eyes
  look.setI(P::eye_texture_size, 256);
  look.setI(P::shadow_resolution, 256);
  return look;
}

inline Image render(Renderer& r, const Look& look, int w, int h) {
  r.updatePupil(look, -1.0);
  r.render(look, w, h);
  return r.readLinear(look);
}

// As the editor's renderer: textures made and read off the calling thread.
inline void useBackgroundTextures(Renderer& r) {
  RenderOptions o;
  o.backgroundTextures = true;
  r.setOptions(o);
}

inline bool samePixels(const Image& a, const Image& b) {
  return a.width == b.width && a.height == b.height && a.channels == b.channels && a.pixels == b.pixels;
}

}  // namespace eyetooth::perftest
