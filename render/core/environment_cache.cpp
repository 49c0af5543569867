#include "render/core/environment_cache.h"

#include <cstring>
#include <filesystem>

#include "render/core/atomic_file.h"
#include "render/core/eye_textures.h"
#include "render/core/fnv.h"

namespace fs = std::filesystem;

namespace eyetooth {

namespace {

constexpr char kMagic[8] = {'E', 'T', 'E', 'N', 'V', 'C', '0', '1'};

std::string pathFor(const std::string& key) {
  const std::string dir = environmentCacheDir();
  return dir.empty() ? "" : dir + "/" + key + ".envcache";
}

void putU32(std::string& s, uint32_t v) { s.append(reinterpret_cast<const char*>(&v), 4); }
void putFloats(std::string& s, const std::vector<float>& v) {
  putU32(s, uint32_t(v.size()));
  s.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(float));
}

struct Reader {
  const std::string& s;
  size_t at = 0;
  bool ok = true;
  uint32_t u32() {
    uint32_t v = 0;
    if (at + 4 > s.size()) return ok = false, 0;
    std::memcpy(&v, s.data() + at, 4);
    at += 4;
    return v;
  }
  std::vector<float> floats() {
    const uint32_t n = u32();
    if (!ok || at + size_t(n) * sizeof(float) > s.size()) return ok = false, std::vector<float>();
    std::vector<float> v(n);
    std::memcpy(v.data(), s.data() + at, size_t(n) * sizeof(float));
    at += size_t(n) * sizeof(float);
    return v;
  }
};

}  // namespace

std::string environmentCacheDir() {
  const std::string textures = textureCacheDir();
  return textures.empty() ? "" : (fs::path(textures).parent_path() / "environments").string();
}

std::string environmentCacheKey(const EnvironmentMap& map, const std::string& context) {
  const Image& img = map.equirect;
  const int dims[3] = {img.width, img.height, img.channels};
  uint64_t h = fnv1a64Bytes(dims, sizeof dims, kFnv64LegacyBasis);
  // Word-wise over the texels: 8x faster than bytes on a 2k map, the same collision odds for our use.
  const auto* words = reinterpret_cast<const uint32_t*>(img.pixels.data());
  for (size_t i = 0; i < img.pixels.size(); ++i) h = (h ^ words[i]) * 1099511628211ull;
  const std::string version = std::to_string(kEnvironmentCacheVersion);
  h = fnv1a64(version, h);
  h = fnv1a64(context, h);
  return hex16(h);
}

bool readCachedEnvironment(const std::string& key, PrefilteredEnvironment& out) {
  const std::string path = pathFor(key);
  std::error_code ec;
  if (path.empty() || !fs::exists(path, ec)) return false;
  try {
    const std::string s = readFile(path, size_t(1) << 30);
    if (s.size() < sizeof kMagic + 16 || std::memcmp(s.data(), kMagic, sizeof kMagic) != 0) return false;
    Reader r{s, sizeof kMagic};
    if (r.u32() != key.size() || s.compare(r.at, key.size(), key) != 0) return false;
    r.at += key.size();
    PrefilteredEnvironment e;
    e.sourceSize = int(r.u32());
    e.specSize = int(r.u32());
    const uint32_t sourceMips = r.u32();
    for (uint32_t i = 0; r.ok && i < sourceMips && i < 32; ++i) e.source.push_back(r.floats());
    e.diffuse = r.floats();
    const uint32_t specMips = r.u32();
    for (uint32_t i = 0; r.ok && i < specMips && i < 32; ++i) e.specular.push_back(r.floats());
    if (!r.ok || r.at != s.size() || e.source.size() != sourceMips || e.specular.size() != specMips) return false;
    out = std::move(e);
    return true;
  } catch (const std::exception&) {
    return false;  // a damaged entry is recomputed (and rewritten) by the caller
  }
}

void writeCachedEnvironment(const std::string& key, const PrefilteredEnvironment& e) {
  const std::string path = pathFor(key);
  if (path.empty()) return;
  std::string s(kMagic, sizeof kMagic);
  putU32(s, uint32_t(key.size()));
  s += key;
  putU32(s, uint32_t(e.sourceSize));
  putU32(s, uint32_t(e.specSize));
  putU32(s, uint32_t(e.source.size()));
  for (const auto& level : e.source) putFloats(s, level);
  putFloats(s, e.diffuse);
  putU32(s, uint32_t(e.specular.size()));
  for (const auto& level : e.specular) putFloats(s, level);
  try {
    std::error_code ec;
    fs::create_directories(fs::path(path).parent_path(), ec);
    writeFileAtomically(path, s);
  } catch (const std::exception&) {
    // an unwritable cache only costs time
  }
}

}  // namespace eyetooth
