#include "render/core/image_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "render/core/shading.h"
#include "render/core/shading_models.h"

namespace eyetooth {

namespace {

// Wang et al. 2004, section III.C: 11×11 circular-symmetric Gaussian, σ = 1.5 px; K1 = 0.01,
// K2 = 0.03 with the dynamic range L = 1 of display values.
constexpr int kRadius = 5;
constexpr double kSigma = 1.5;
constexpr double kC1 = (0.01 * 1.0) * (0.01 * 1.0);
constexpr double kC2 = (0.03 * 1.0) * (0.03 * 1.0);
// The relative error's floor: keeps |a − b| / |b| finite on black (linear units).
constexpr double kRelativeFloor = 0.01;

std::string sizeOf(const Image& i) { return std::to_string(i.width) + "x" + std::to_string(i.height); }

void requireSameSize(const Image& a, const Image& b, const char* what) {
  if (a.width != b.width || a.height != b.height)
    throw std::invalid_argument(std::string(what) + " sizes differ: " + sizeOf(a) + " and " + sizeOf(b));
}

bool finiteRgb(const float* p) { return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]); }

// The linear value of channel c: grey images (1 or 2 channels) repeat channel 0.
const float* pixel(const Image& i, size_t p) { return &i.pixels[p * size_t(i.channels)]; }
float channel(const Image& i, const float* px, int c) { return i.channels >= 3 ? px[c] : px[0]; }

double displayValue(double linear, const MetricsOptions& o) {
  if (o.display == DisplayTransform::EncodeOnly) return shading::srgbEncode(linear);
  return shading::srgbEncode(shading::filmic(linear * std::exp2(o.exposure)));
}

// One separable pass of the normalised Gaussian along x or y; the window is cut at the image
// border and its weights renormalised (the 2-D window is a product, so this is exact in 2-D).
// Planes are double: σ² = E[x²] − μ² cancels, and float planes would err by ~1e-7, ~1e-4 of C2
// (about 56 bytes a pixel while the map is made: ~0.5 GB for a 4K frame).
std::vector<double> blurPass(const std::vector<double>& src, int w, int h, bool alongX) {
  double g[2 * kRadius + 1];
  for (int k = -kRadius; k <= kRadius; ++k) g[k + kRadius] = std::exp(-0.5 * k * k / (kSigma * kSigma));
  std::vector<double> out(src.size());
  const int n = alongX ? w : h;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int i = alongX ? x : y;
      double sum = 0.0, weight = 0.0;
      for (int k = std::max(-kRadius, -i); k <= std::min(kRadius, n - 1 - i); ++k) {
        const size_t q = alongX ? size_t(y) * w + (x + k) : size_t(y + k) * w + x;
        sum += g[k + kRadius] * src[q];
        weight += g[k + kRadius];
      }
      out[size_t(y) * w + x] = sum / weight;
    }
  return out;
}

// The Gaussian-weighted local mean of f(x_p, y_p) over each pixel's window.
template <class F>
std::vector<double> localMean(const std::vector<float>& x, const std::vector<float>& y, int w, int h, F f) {
  std::vector<double> q(x.size());
  for (size_t p = 0; p < q.size(); ++p) q[p] = f(double(x[p]), double(y[p]));
  return blurPass(blurPass(q, w, h, true), w, h, false);
}

// Sums of one region; result() turns them into the metrics.
struct Accumulator {
  size_t pixels = 0, nonFinite = 0;
  double sumAbs = 0.0, sumSq = 0.0, maxAbs = 0.0, sumRel = 0.0, sumSsim = 0.0;

  ImageMetrics result() const {
    ImageMetrics m;
    m.pixels = pixels;
    m.nonFinite = nonFinite;
    if (pixels == 0) {
      m.mae = m.rmse = m.maxAbs = m.relative = m.ssim = std::numeric_limits<double>::quiet_NaN();
      return m;
    }
    const double n = 3.0 * double(pixels);
    m.mae = sumAbs / n;
    m.rmse = std::sqrt(sumSq / n);
    m.maxAbs = maxAbs;
    m.relative = sumRel / n;
    m.ssim = sumSsim / double(pixels);
    return m;
  }
};

// Two images and their SSIM map; add() puts pixel p into a region's sums.
class Comparison {
 public:
  Comparison(const Image& a, const Image& b, const MetricsOptions& o) : a_(a), b_(b) {
    requireSameSize(a, b, "image");
    ssim_ = ssimMap(displayLuma(a, o), displayLuma(b, o));
  }
  size_t size() const { return size_t(a_.width) * a_.height; }

  void add(size_t p, Accumulator& acc) const {
    const float* pa = pixel(a_, p);
    const float* pb = pixel(b_, p);
    float va[3], vb[3];
    for (int c = 0; c < 3; ++c) va[c] = channel(a_, pa, c), vb[c] = channel(b_, pb, c);
    if (!finiteRgb(va) || !finiteRgb(vb)) {
      ++acc.nonFinite;
      return;
    }
    ++acc.pixels;
    for (int c = 0; c < 3; ++c) {
      const double d = std::abs(double(va[c]) - double(vb[c]));
      acc.sumAbs += d;
      acc.sumSq += d * d;
      acc.maxAbs = std::max(acc.maxAbs, d);
      acc.sumRel += d / (std::abs(double(vb[c])) + kRelativeFloor);
    }
    acc.sumSsim += ssim_[p];
  }

 private:
  const Image& a_;
  const Image& b_;
  std::vector<float> ssim_;
};

std::string regionName(int id) {
  const ShadingModelInfo* info = shadingModelForMaterialId(id);
  return info ? info->name : "material_" + std::to_string(id);
}

}  // namespace

Image displayLuma(const Image& linear, const MetricsOptions& options) {
  Image out(linear.width, linear.height, 1);
  for (size_t p = 0; p < out.pixels.size(); ++p) {
    const float* px = pixel(linear, p);
    float v[3];
    for (int c = 0; c < 3; ++c) v[c] = channel(linear, px, c);
    if (!finiteRgb(v)) continue;  // 0, as shaders/post_tonemap.frag writes NaN and Inf
    out.pixels[p] = float(0.2126 * displayValue(v[0], options) + 0.7152 * displayValue(v[1], options) +
                          0.0722 * displayValue(v[2], options));
  }
  return out;
}

std::vector<float> ssimMap(const Image& lumaA, const Image& lumaB) {
  requireSameSize(lumaA, lumaB, "luma image");
  const int w = lumaA.width, h = lumaA.height;
  const size_t n = size_t(w) * h;
  std::vector<float> x(n), y(n);
  for (size_t p = 0; p < n; ++p) {
    x[p] = lumaA.pixels[p * size_t(lumaA.channels)];
    y[p] = lumaB.pixels[p * size_t(lumaB.channels)];
  }
  const std::vector<double> mx = localMean(x, y, w, h, [](double a, double) { return a; });
  const std::vector<double> my = localMean(x, y, w, h, [](double, double b) { return b; });
  const std::vector<double> exx = localMean(x, y, w, h, [](double a, double) { return a * a; });
  const std::vector<double> eyy = localMean(x, y, w, h, [](double, double b) { return b * b; });
  const std::vector<double> exy = localMean(x, y, w, h, [](double a, double b) { return a * b; });
  std::vector<float> map(n);
  for (size_t p = 0; p < n; ++p) {
    // Wang et al. 2004, eq. 13, with σ² = E[x²] − μ². Rounding can make σ² slightly negative
    // (~1e-16), far below C2 = 9e-4, which keeps the denominator positive. Not clamped: for
    // identical images numerator and denominator are then the same number.
    const double ux = mx[p], uy = my[p];
    const double vx = exx[p] - ux * ux, vy = eyy[p] - uy * uy;
    const double cxy = exy[p] - ux * uy;
    map[p] = float(((2.0 * ux * uy + kC1) * (2.0 * cxy + kC2)) / ((ux * ux + uy * uy + kC1) * (vx + vy + kC2)));
  }
  return map;
}

ImageMetrics compareImages(const Image& a, const Image& b, const std::vector<uint8_t>& mask,
                           const MetricsOptions& options) {
  const Comparison cmp(a, b, options);
  if (!mask.empty() && mask.size() != cmp.size())
    throw std::invalid_argument("mask has " + std::to_string(mask.size()) + " pixels, the images " +
                                std::to_string(cmp.size()));
  Accumulator acc;
  for (size_t p = 0; p < cmp.size(); ++p)
    if (mask.empty() || mask[p]) cmp.add(p, acc);
  return acc.result();
}

int materialIdAt(const Image& materialIds, int x, int y) {
  const float v = materialIds.at(x, y)[0];
  return std::isfinite(v) && v >= 0.0f ? int(std::lround(v)) : -1;
}

std::vector<RegionMetrics> compareByMaterial(const Image& a, const Image& b, const Image& materialIds,
                                             const MetricsOptions& options) {
  requireSameSize(a, materialIds, "image and material");
  const Comparison cmp(a, b, options);
  Accumulator all, foreground;
  std::map<int, Accumulator> byId;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const size_t p = size_t(y) * a.width + x;
      const int id = materialIdAt(materialIds, x, y);
      cmp.add(p, all);
      if (id <= ET_MATERIAL_NONE) continue;
      cmp.add(p, foreground);
      cmp.add(p, byId[id]);
    }
  std::vector<RegionMetrics> out = {{"all", -1, all.result()}, {"foreground", -1, foreground.result()}};
  for (const auto& [id, acc] : byId) out.push_back({regionName(id), id, acc.result()});
  return out;
}

std::vector<RegionMetrics> compareMaterials(const Image& a, const Image& b, const Image& materialIds,
                                            const std::vector<int>& ids, const MetricsOptions& options) {
  requireSameSize(a, materialIds, "image and material");
  const Comparison cmp(a, b, options);
  std::vector<Accumulator> acc(ids.size());
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const int id = materialIdAt(materialIds, x, y);
      for (size_t i = 0; i < ids.size(); ++i)
        if (ids[i] == id) cmp.add(size_t(y) * a.width + x, acc[i]);
    }
  std::vector<RegionMetrics> out;
  for (size_t i = 0; i < ids.size(); ++i) out.push_back({regionName(ids[i]), ids[i], acc[i].result()});
  return out;
}

Image absoluteDifference(const Image& a, const Image& b) {
  requireSameSize(a, b, "image");
  Image out(a.width, a.height, 4);
  for (size_t p = 0; p < size_t(a.width) * a.height; ++p) {
    const float *pa = pixel(a, p), *pb = pixel(b, p);
    for (int c = 0; c < 3; ++c) out.pixels[p * 4 + c] = std::abs(channel(a, pa, c) - channel(b, pb, c));
    out.pixels[p * 4 + 3] = 1.0f;
  }
  return out;
}

Image falseColourDifference(const Image& a, const Image& b, double scale) {
  // A heat ramp, display values: black, blue, red, yellow, white at t = 0, 1/4, 1/2, 3/4, 1.
  static const float kRamp[5][3] = {{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {1, 1, 0}, {1, 1, 1}};
  const Image d = absoluteDifference(a, b);
  Image out(a.width, a.height, 4);
  for (size_t p = 0; p < size_t(a.width) * a.height; ++p) {
    const float* e = &d.pixels[p * 4];
    double t = (double(e[0]) + e[1] + e[2]) / 3.0 / (scale > 0.0 ? scale : 1.0);
    t = std::isfinite(t) ? std::clamp(t, 0.0, 1.0) * 4.0 : 4.0;  // NaN/Inf: white, the worst
    const int i = std::min(int(t), 3);
    const float f = float(t - i);
    for (int c = 0; c < 3; ++c) out.pixels[p * 4 + c] = kRamp[i][c] + f * (kRamp[i + 1][c] - kRamp[i][c]);
    out.pixels[p * 4 + 3] = 1.0f;
  }
  return out;
}

}  // namespace eyetooth
