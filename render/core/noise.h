// Deterministic procedural noise for the generated textures: integer hashing,
// no global state, so a seed always gives the same bytes.
#pragma once
#include <cmath>
#include <cstdint>

namespace eyetooth::noise {

inline uint32_t hash(uint32_t x) {
  x ^= x >> 16; x *= 0x7feb352dU; x ^= x >> 15; x *= 0x846ca68bU; x ^= x >> 16;
  return x;
}
inline uint32_t hash(int x, int y, int z, uint32_t seed) {
  return hash(uint32_t(x) * 0x8da6b343U ^ hash(uint32_t(y) * 0xd8163841U ^ hash(uint32_t(z) * 0xcb1ab31fU ^ seed)));
}
// Uniform in [0, 1).
inline float rand01(uint32_t h) { return float(h >> 8) * (1.0f / 16777216.0f); }

inline float smooth(float t) { return t * t * t * (t * (t * 6 - 15) + 10); }

// Value noise in [-1, 1], smooth (quintic), 3D.
inline float value3(float x, float y, float z, uint32_t seed) {
  const int xi = int(std::floor(x)), yi = int(std::floor(y)), zi = int(std::floor(z));
  const float fx = smooth(x - xi), fy = smooth(y - yi), fz = smooth(z - zi);
  float c[2][2][2];
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k) c[i][j][k] = rand01(hash(xi + i, yi + j, zi + k, seed)) * 2.0f - 1.0f;
  auto lerp = [](float a, float b, float t) { return a + (b - a) * t; };
  const float x00 = lerp(c[0][0][0], c[1][0][0], fx), x10 = lerp(c[0][1][0], c[1][1][0], fx);
  const float x01 = lerp(c[0][0][1], c[1][0][1], fx), x11 = lerp(c[0][1][1], c[1][1][1], fx);
  return lerp(lerp(x00, x10, fy), lerp(x01, x11, fy), fz);
}

// Fractal sum of `octaves` value-noise layers, roughly in [-1, 1].
inline float fbm3(float x, float y, float z, int octaves, uint32_t seed, float lacunarity = 2.0f, float gain = 0.5f) {
  float sum = 0, amp = 0.5f, norm = 0;
  for (int o = 0; o < octaves; ++o) {
    sum += amp * value3(x, y, z, seed + uint32_t(o) * 1013u);
    norm += amp;
    x *= lacunarity; y *= lacunarity; z *= lacunarity;
    amp *= gain;
  }
  return sum / norm;
}

}  // namespace eyetooth::noise
