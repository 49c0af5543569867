// The disk cache of prefiltered environments (issue 14), beside the generated textures:
// $EYETOOTH_CACHE_DIR/environments, else $XDG_CACHE_HOME/eyetooth/environments, else
// ~/.cache/eyetooth/environments. An entry holds every level EnvironmentGpu::upload
// computes as raw RGBA32F texels, so a cached environment renders bit for bit like a
// freshly prefiltered one. Keyed by the map's content, the prefilter's shader sources,
// the GL device and kEnvironmentCacheVersion. A missing, damaged or unwritable cache only
// costs time, never fails a render.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "render/core/environment.h"

namespace eyetooth {

// Bump when the prefilter changes in a way its shader sources do not show (e.g. planFor()).
constexpr int kEnvironmentCacheVersion = 1;

struct PrefilteredEnvironment {
  int sourceSize = 0;  // face size of the unfiltered cube (mip 0)
  int specSize = 0;    // face size of the specular chain's mip 0
  std::vector<std::vector<float>> source;    // per mip: 6 faces, RGBA32F
  std::vector<float> diffuse;                // 6 faces of ET_ENV_DIFFUSE_SIZE^2, RGBA32F
  std::vector<std::vector<float>> specular;  // per mip: 6 × ET_ENV_SPEC_LAYERS faces, RGBA32F
};

std::string environmentCacheDir();  // "" when no cache folder can be named
// Hex key of the map's pixels and `context` (what else decides the texels: shader
// sources, device, version).
std::string environmentCacheKey(const EnvironmentMap& map, const std::string& context);
// false when the entry is absent, damaged or written under another key.
bool readCachedEnvironment(const std::string& key, PrefilteredEnvironment& out);
// Atomic; errors are swallowed (an unwritable cache only costs time).
void writeCachedEnvironment(const std::string& key, const PrefilteredEnvironment& env);

}  // namespace eyetooth
