// Cold = warm (#15 item 5): a generated texture read back from the cache is bit-identical to
// the one generated, so frames do not depend on whether the cache was warm.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <Imath/half.h>

#include <cstring>
#include <filesystem>

#include "render/core/eye_textures.h"

namespace fs = std::filesystem;
using namespace eyetooth;

namespace {

bool bitIdentical(const Image& a, const Image& b) {
  return a.width == b.width && a.height == b.height && a.channels == b.channels &&
         std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(float)) == 0;
}

}  // namespace

TEST(TextureCache, ColdAndWarmAreBitIdentical) {
  const fs::path dir = fs::temp_directory_path() / ("eyetooth-cache-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  setenv("EYETOOTH_CACHE_DIR", dir.c_str(), 1);
  IrisTextureParams iris;
  iris.size = 128;
  ScleraTextureParams sclera;
  sclera.size = 128;
  const Image irisCold = cachedIrisTexture(iris), scleraCold = cachedScleraTexture(sclera);
  ASSERT_TRUE(fs::exists(dir / "textures")) << "the cold call wrote the cache";
  int files = 0;
  for (auto& e : fs::directory_iterator(dir / "textures")) files += e.path().extension() == ".exr";
  ASSERT_EQ(files, 2);
  const Image irisWarm = cachedIrisTexture(iris), scleraWarm = cachedScleraTexture(sclera);
  EXPECT_TRUE(bitIdentical(irisCold, generateIrisTexture(iris)));
  EXPECT_TRUE(bitIdentical(irisCold, irisWarm)) << "iris: warm cache differs from cold";
  EXPECT_TRUE(bitIdentical(scleraCold, scleraWarm)) << "sclera: warm cache differs from cold";
  // The texels are not all representable as half: the test would pass with any storage otherwise.
  bool needsFloat = false;
  for (float x : irisCold.pixels) needsFloat |= float(half(x)) != x;
  EXPECT_TRUE(needsFloat);
  unsetenv("EYETOOTH_CACHE_DIR");
  fs::remove_all(dir);
}
