#include "render/core/cryptomatte.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>

namespace eyetooth {

uint32_t murmurHash3_32(std::string_view data, uint32_t seed) {
  // MurmurHash3_x86_32 (Austin Appleby, public domain), little-endian blocks of 4 bytes.
  constexpr uint32_t c1 = 0xcc9e2d51u, c2 = 0x1b873593u;
  auto rotl = [](uint32_t x, int r) { return (x << r) | (x >> (32 - r)); };
  const auto* p = reinterpret_cast<const unsigned char*>(data.data());
  const size_t n = data.size(), blocks = n / 4;
  uint32_t h = seed;
  for (size_t i = 0; i < blocks; ++i) {
    uint32_t k = uint32_t(p[i * 4]) | uint32_t(p[i * 4 + 1]) << 8 | uint32_t(p[i * 4 + 2]) << 16 |
                 uint32_t(p[i * 4 + 3]) << 24;
    k *= c1;
    k = rotl(k, 15);
    k *= c2;
    h ^= k;
    h = rotl(h, 13);
    h = h * 5 + 0xe6546b64u;
  }
  const unsigned char* tail = p + blocks * 4;
  uint32_t k = 0;
  switch (n & 3) {
    case 3: k ^= uint32_t(tail[2]) << 16; [[fallthrough]];
    case 2: k ^= uint32_t(tail[1]) << 8; [[fallthrough]];
    case 1:
      k ^= uint32_t(tail[0]);
      k *= c1;
      k = rotl(k, 15);
      k *= c2;
      h ^= k;
  }
  h ^= uint32_t(n);
  h ^= h >> 16;
  h *= 0x85ebca6bu;
  h ^= h >> 13;
  h *= 0xc2b2ae35u;
  h ^= h >> 16;
  return h;
}

namespace {
uint32_t idBits(std::string_view name) {
  uint32_t h = murmurHash3_32(name);
  const uint32_t exponent = (h >> 23) & 255u;
  if (exponent == 0 || exponent == 255) h ^= 1u << 23;  // never denormal, inf or NaN
  return h;
}
}  // namespace

float cryptomatteId(std::string_view name) {
  const uint32_t bits = idBits(name);
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

std::string cryptomatteHex(std::string_view name) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%08x", idBits(name));
  return buf;
}

Image cryptomatteRanks(const Image& ids, int s, int ranks, int coveredChannel,
                       const std::function<std::string(int)>& nameOf) {
  s = std::max(s, 1);
  const int w = ids.width / s, h = ids.height / s;
  Image out(w, h, 2 * ranks);
  std::map<int, float> idOf;  // id -> its float, hashed once
  std::vector<std::pair<int, int>> counts;  // (id, samples)
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      counts.clear();
      for (int j = 0; j < s; ++j)
        for (int i = 0; i < s; ++i) {
          const float* px = ids.at(x * s + i, y * s + j);
          if (!(px[coveredChannel] > 0.0f)) continue;
          const int id = int(std::lround(px[0]));
          auto it = std::find_if(counts.begin(), counts.end(), [&](auto& c) { return c.first == id; });
          if (it == counts.end()) counts.push_back({id, 1});
          else ++it->second;
        }
      // Most covering first; equal counts by id, so the order never depends on the samples' order.
      std::sort(counts.begin(), counts.end(),
                [](auto& a, auto& b) { return a.second != b.second ? a.second > b.second : a.first < b.first; });
      float* o = out.at(x, y);
      int r = 0;
      for (auto& [id, n] : counts) {
        if (r >= ranks) break;
        auto f = idOf.find(id);
        if (f == idOf.end()) {
          const std::string name = nameOf(id);
          f = idOf.emplace(id, name.empty() ? 0.0f : cryptomatteId(name)).first;
        }
        if (f->second == 0.0f) continue;
        o[2 * r] = f->second;
        o[2 * r + 1] = float(n) / float(s * s);
        ++r;
      }
    }
  return out;
}

std::vector<std::pair<std::string, std::string>> cryptomatteAttributes(const std::string& layer,
                                                                       const std::vector<std::string>& names) {
  const std::string key = "cryptomatte/" + cryptomatteHex(layer).substr(0, 7) + "/";
  nlohmann::ordered_json manifest = nlohmann::ordered_json::object();
  for (const std::string& n : names) manifest[n] = cryptomatteHex(n);
  return {{key + "name", layer},
          {key + "hash", "MurmurHash3_32"},
          {key + "conversion", "uint32_to_float32"},
          {key + "manifest", manifest.dump()}};
}

}  // namespace eyetooth
