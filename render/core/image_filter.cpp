#include "render/core/image_filter.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace eyetooth {

float blackmanHarris(float x, float width) {
  const float half = 0.5f * width;
  if (!(std::fabs(x) < half)) return 0.0f;
  const double t = 0.5 * (double(x) / half + 1.0);  // 0..1 across the window
  constexpr double kTwoPi = 6.283185307179586;
  return float(0.35875 - 0.48829 * std::cos(kTwoPi * t) + 0.14128 * std::cos(2 * kTwoPi * t) -
               0.01168 * std::cos(3 * kTwoPi * t));
}

namespace {

// For each output sample along one axis: the first source index and the normalised weights.
struct Taps {
  std::vector<int> first;      // per output sample
  std::vector<int> count;      // per output sample
  std::vector<float> weights;  // count[i] weights of sample i, at offset[i]
  std::vector<size_t> offset;
};

Taps tapsFor(int srcN, int dstN) {
  Taps t;
  t.first.resize(size_t(dstN));
  t.count.resize(size_t(dstN));
  t.offset.resize(size_t(dstN));
  const double scale = double(srcN) / dstN;          // source pixels per output pixel
  const double stretch = std::max(scale, 1.0);       // the filter widens when shrinking
  const double radius = 0.5 * kResampleFilterWidth * stretch;
  for (int o = 0; o < dstN; ++o) {
    const double centre = (o + 0.5) * scale;         // in source pixel coordinates
    const int lo = int(std::floor(centre - radius)), hi = int(std::ceil(centre + radius));
    t.offset[size_t(o)] = t.weights.size();
    t.first[size_t(o)] = lo;
    double sum = 0.0;
    const size_t start = t.weights.size();
    for (int i = lo; i <= hi; ++i) {
      const float w = blackmanHarris(float((i + 0.5 - centre) / stretch));
      t.weights.push_back(w);
      sum += w;
    }
    for (size_t k = start; k < t.weights.size(); ++k) t.weights[k] = float(t.weights[k] / sum);
    t.count[size_t(o)] = hi - lo + 1;
  }
  return t;
}

}  // namespace

Image resizeBlackmanHarris(const Image& src, int w, int h) {
  if (src.width == w && src.height == h) return src;
  const int nc = src.channels;
  const Taps tx = tapsFor(src.width, w), ty = tapsFor(src.height, h);
  // Horizontal pass: src.height rows of w pixels.
  PixelBuffer mid(size_t(w) * size_t(src.height) * size_t(nc));  // every value is written below
  std::vector<float> acc(static_cast<size_t>(nc));
  for (int y = 0; y < src.height; ++y) {
    const float* row = &src.pixels[size_t(y) * src.width * nc];
    float* out = &mid[size_t(y) * w * nc];
    for (int x = 0; x < w; ++x) {
      std::fill(acc.begin(), acc.end(), 0.0f);
      const float* wt = &tx.weights[tx.offset[size_t(x)]];
      for (int k = 0; k < tx.count[size_t(x)]; ++k) {
        const int sx = std::clamp(tx.first[size_t(x)] + k, 0, src.width - 1);
        const float* p = row + size_t(sx) * nc;
        for (int c = 0; c < nc; ++c) acc[size_t(c)] += wt[k] * p[c];
      }
      std::copy(acc.begin(), acc.end(), out + size_t(x) * nc);
    }
  }
  // Vertical pass: whole rows at a time, so the inner loop runs along memory.
  Image dst(w, h, nc);
  const size_t rowLen = size_t(w) * nc;
  for (int y = 0; y < h; ++y) {
    float* out = &dst.pixels[size_t(y) * rowLen];
    const float* wt = &ty.weights[ty.offset[size_t(y)]];
    for (int k = 0; k < ty.count[size_t(y)]; ++k) {
      const int sy = std::clamp(ty.first[size_t(y)] + k, 0, src.height - 1);
      const float* in = &mid[size_t(sy) * rowLen];
      const float wk = wt[k];
      for (size_t i = 0; i < rowLen; ++i) out[i] += wk * in[i];
    }
  }
  return dst;
}

}  // namespace eyetooth
