// `eyetooth compare`'s numbers (render/core/image_metrics.h) on images whose answers are known
// by hand: identical, a constant offset, a two-value pattern, masks, the per-material split,
// SSIM's analytic constant case, and the material layer read back from an EXR.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "render/core/exr_writer.h"
#include "render/core/image.h"
#include "render/core/image_metrics.h"
#include "render/core/shading.h"
#include "shaders/common_constants.h"

using namespace eyetooth;

namespace {

// A smooth gradient with dyadic values (exact in float, so offsets by 0.25 stay exact).
Image gradient(int w, int h) {
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float* p = img.at(x, y);
      p[0] = float(x) / 32.0f, p[1] = float(y) / 64.0f, p[2] = 0.125f, p[3] = 1.0f;
    }
  return img;
}

Image constant(int w, int h, float r, float g, float b) {
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float* p = img.at(x, y);
      p[0] = r, p[1] = g, p[2] = b, p[3] = 1.0f;
    }
  return img;
}

// Deterministic uniform noise in [-amp, amp] (a 32-bit LCG; no platform RNG, same numbers everywhere).
Image withNoise(const Image& src, float amp) {
  Image img = src;
  uint32_t s = 12345u;
  for (size_t i = 0; i < img.pixels.size(); ++i) {
    if (i % 4 == 3) continue;
    s = s * 1664525u + 1013904223u;
    img.pixels[i] += amp * (float(s >> 8) / float(1u << 24) * 2.0f - 1.0f);
  }
  return img;
}

const RegionMetrics* region(const std::vector<RegionMetrics>& r, const std::string& name) {
  for (const RegionMetrics& x : r)
    if (x.name == name) return &x;
  return nullptr;
}

}  // namespace

TEST(ImageMetrics, IdenticalImagesHaveNoErrorAndSsimOne) {
  const Image a = withNoise(gradient(37, 23), 0.1f);
  const ImageMetrics m = compareImages(a, a);
  EXPECT_EQ(m.pixels, 37u * 23u);
  EXPECT_EQ(m.mae, 0.0);
  EXPECT_EQ(m.rmse, 0.0);
  EXPECT_EQ(m.maxAbs, 0.0);
  EXPECT_EQ(m.relative, 0.0);
  EXPECT_EQ(m.ssim, 1.0);  // exactly: numerator and denominator are the same number
}

TEST(ImageMetrics, ConstantOffsetGivesThatOffsetExactly) {
  const Image a = gradient(16, 8);
  Image b = a;
  for (size_t i = 0; i < b.pixels.size(); ++i)
    if (i % 4 != 3) b.pixels[i] += 0.25f;  // dyadic: exact in float and in every sum
  const ImageMetrics m = compareImages(a, b);
  EXPECT_EQ(m.mae, 0.25);
  EXPECT_EQ(m.rmse, 0.25);
  EXPECT_EQ(m.maxAbs, 0.25);
  EXPECT_LT(m.ssim, 1.0);  // a brighter image is a different one on screen
}

TEST(ImageMetrics, TwoValuePatternGivesHandComputedNumbers) {
  // A checkerboard: half the pixels are (0.5, 0.25, 0), the others black; B is black.
  Image a(4, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x)
      if ((x + y) % 2 == 0) a.at(x, y)[0] = 0.5f, a.at(x, y)[1] = 0.25f;
  const Image b(4, 4);
  const ImageMetrics m = compareImages(a, b);
  EXPECT_EQ(m.pixels, 16u);
  // MAE = (8 · (0.5 + 0.25 + 0)) / (16 · 3) = 0.125; RMSE = sqrt(8 · (0.25 + 0.0625) / 48).
  EXPECT_DOUBLE_EQ(m.mae, 0.125);
  EXPECT_DOUBLE_EQ(m.rmse, std::sqrt(2.5 / 48.0));
  EXPECT_EQ(m.maxAbs, 0.5);
  // relative: |a − b| / (|b| + 0.01) with b = 0 is MAE / 0.01.
  EXPECT_NEAR(m.relative, 12.5, 1e-12);
}

TEST(ImageMetrics, MaskRestrictsThePixels) {
  // The error is in the right half only (0.5 in every channel).
  const Image a = constant(8, 4, 0.25f, 0.25f, 0.25f);
  Image b = a;
  for (int y = 0; y < 4; ++y)
    for (int x = 4; x < 8; ++x)
      for (int c = 0; c < 3; ++c) b.at(x, y)[c] = 0.75f;
  std::vector<uint8_t> left(32, 0), right(32, 0);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 8; ++x) (x < 4 ? left : right)[size_t(y) * 8 + x] = 1;
  const ImageMetrics l = compareImages(a, b, left), r = compareImages(a, b, right), all = compareImages(a, b);
  EXPECT_EQ(l.pixels, 16u);
  EXPECT_EQ(l.mae, 0.0);
  EXPECT_EQ(r.pixels, 16u);
  EXPECT_EQ(r.mae, 0.5);
  EXPECT_EQ(r.rmse, 0.5);
  EXPECT_EQ(all.mae, 0.25);
  EXPECT_EQ(all.rmse, std::sqrt(0.125));
  // The SSIM map is computed over the whole image: the left half's windows near the edge see
  // the right half, so its SSIM is below 1 although its own pixels agree.
  EXPECT_LT(l.ssim, 1.0);
  EXPECT_GT(l.ssim, r.ssim);
  // An empty region has no metrics (NaN), not zero ones.
  const ImageMetrics none = compareImages(a, b, std::vector<uint8_t>(32, 0));
  EXPECT_EQ(none.pixels, 0u);
  EXPECT_TRUE(std::isnan(none.mae) && std::isnan(none.ssim));
  EXPECT_THROW(compareImages(a, b, std::vector<uint8_t>(31, 1)), std::invalid_argument);
}

TEST(ImageMetrics, SsimDropsForNoiseAndIsSymmetric) {
  const Image a = gradient(48, 40);
  const Image b = withNoise(a, 0.05f), c = withNoise(a, 0.2f);
  const ImageMetrics ab = compareImages(a, b), ba = compareImages(b, a), ac = compareImages(a, c);
  EXPECT_LT(ab.ssim, 0.99);
  EXPECT_GT(ab.ssim, 0.0);
  EXPECT_LT(ac.ssim, ab.ssim);  // more noise, less similar
  EXPECT_EQ(ab.ssim, ba.ssim);  // eq. 13 is symmetric in x and y, and so is every sum here
  EXPECT_EQ(ab.mae, ba.mae);
  EXPECT_EQ(ab.rmse, ba.rmse);
}

TEST(ImageMetrics, SsimOfTwoConstantsIsTheLuminanceTerm) {
  // σ = 0 everywhere: SSIM = (2 μa μb + C1) / (μa² + μb² + C1). With sRGB-only display values,
  // linear 0 and 1 are luma 0 and 1: SSIM = C1 / (1 + C1), C1 = 1e-4, at every pixel, the
  // border's cut windows included.
  MetricsOptions o;
  o.display = DisplayTransform::EncodeOnly;
  const ImageMetrics m = compareImages(constant(13, 7, 0, 0, 0), constant(13, 7, 1, 1, 1), {}, o);
  EXPECT_NEAR(m.ssim, 1e-4 / (1.0 + 1e-4), 1e-9);
  // Grey 0.5 against 0.25 on the filmic display path, luma from the CPU twins of post_tonemap.frag.
  o = {};
  o.exposure = 1.0;
  const double da = shading::srgbEncode(shading::filmic(0.5 * 2.0)),
               db = shading::srgbEncode(shading::filmic(0.25 * 2.0));
  const ImageMetrics g = compareImages(constant(9, 9, 0.5f, 0.5f, 0.5f), constant(9, 9, 0.25f, 0.25f, 0.25f), {}, o);
  // 1e-6: the luma planes are float (display values to ~6e-8), the statistics double.
  EXPECT_NEAR(g.ssim, (2 * da * db + 1e-4) / (da * da + db * db + 1e-4), 1e-6);
}

TEST(ImageMetrics, DisplayLumaIsTheToneMappedRec709Luma) {
  Image lin(2, 1);
  lin.at(0, 0)[0] = 0.18f, lin.at(0, 0)[1] = 0.5f, lin.at(0, 0)[2] = 2.0f;
  lin.at(1, 0)[0] = std::nanf("");
  MetricsOptions o;
  o.exposure = -1.0;
  const Image l = displayLuma(lin, o);
  auto d = [](double x) { return shading::srgbEncode(shading::filmic(x * 0.5)); };
  EXPECT_NEAR(l.pixels[0], 0.2126 * d(0.18) + 0.7152 * d(0.5) + 0.0722 * d(2.0), 1e-6);
  EXPECT_EQ(l.pixels[1], 0.0f);  // NaN shows as black, as the tone-map pass writes it
}

TEST(ImageMetrics, NonFinitePixelsAreLeftOutAndCounted) {
  const Image a = constant(4, 4, 0.5f, 0.5f, 0.5f);
  Image b = constant(4, 4, 0.75f, 0.75f, 0.75f);
  b.at(1, 2)[1] = INFINITY;
  const ImageMetrics m = compareImages(a, b);
  EXPECT_EQ(m.pixels, 15u);
  EXPECT_EQ(m.nonFinite, 1u);
  EXPECT_EQ(m.mae, 0.25);
  EXPECT_EQ(m.maxAbs, 0.25);
}

TEST(ImageMetrics, DifferentSizesAreRefusedNamingBoth) {
  try {
    compareImages(Image(4, 3), Image(3, 4));
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("4x3 and 3x4"), std::string::npos) << e.what();
  }
}

TEST(ImageMetrics, PerMaterialSplitGivesKnownNumbers) {
  // 4x2: columns 0-1 sclera (error 0.25), column 2 iris (error 0.5), column 3 background (none).
  Image ids(4, 2, 1);
  const Image a = constant(4, 2, 0.25f, 0.25f, 0.25f);
  Image b = a;
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) {
      ids.at(x, y)[0] = float(x < 2 ? ET_MATERIAL_SCLERA : x == 2 ? ET_MATERIAL_IRIS : ET_MATERIAL_NONE);
      for (int c = 0; c < 3; ++c) b.at(x, y)[c] += x < 2 ? 0.25f : x == 2 ? 0.5f : 0.0f;
    }
  const std::vector<RegionMetrics> r = compareByMaterial(a, b, ids);
  ASSERT_EQ(r.size(), 4u);
  EXPECT_EQ(r[0].name, "all");
  EXPECT_EQ(r[1].name, "foreground");
  EXPECT_EQ(r[2].name, "sclera");  // ascending material id
  EXPECT_EQ(r[3].name, "iris");
  EXPECT_EQ(r[2].materialId, ET_MATERIAL_SCLERA);
  EXPECT_EQ(r[0].metrics.pixels, 8u);
  EXPECT_EQ(r[0].metrics.mae, (4 * 0.25 + 2 * 0.5) / 8);
  EXPECT_EQ(r[1].metrics.pixels, 6u);
  EXPECT_DOUBLE_EQ(r[1].metrics.mae, (4 * 0.25 + 2 * 0.5) / 6);
  EXPECT_DOUBLE_EQ(r[1].metrics.rmse, std::sqrt((4 * 0.0625 + 2 * 0.25) / 6));
  EXPECT_EQ(r[2].metrics.pixels, 4u);
  EXPECT_EQ(r[2].metrics.mae, 0.25);
  EXPECT_EQ(r[2].metrics.rmse, 0.25);
  EXPECT_EQ(r[3].metrics.pixels, 2u);
  EXPECT_EQ(r[3].metrics.mae, 0.5);
  EXPECT_EQ(r[3].metrics.maxAbs, 0.5);

  // Chosen materials only, in the order asked; one the image lacks has 0 pixels and no numbers.
  const std::vector<RegionMetrics> s = compareMaterials(a, b, ids, {ET_MATERIAL_IRIS, ET_MATERIAL_TEETH});
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].name, "iris");
  EXPECT_EQ(s[0].metrics.mae, 0.5);
  EXPECT_EQ(s[1].name, "teeth");
  EXPECT_EQ(s[1].metrics.pixels, 0u);
  EXPECT_TRUE(std::isnan(s[1].metrics.rmse));

  // An id the registry does not know keeps its number.
  ids.at(3, 0)[0] = 42.0f;
  EXPECT_TRUE(region(compareByMaterial(a, b, ids), "material_42"));
  EXPECT_THROW(compareByMaterial(a, b, Image(3, 2, 1)), std::invalid_argument);
}

TEST(ImageMetrics, DiffImages) {
  const Image a = constant(2, 1, 0.5f, 0.25f, 0.0f), b = constant(2, 1, 0.25f, 0.5f, 0.0f);
  const Image d = absoluteDifference(a, b);
  EXPECT_EQ(d.pixels[0], 0.25f);
  EXPECT_EQ(d.pixels[1], 0.25f);
  EXPECT_EQ(d.pixels[2], 0.0f);
  EXPECT_EQ(d.pixels[3], 1.0f);
  // Mean error 1/6 against a scale of 1/3: half way up the ramp, pure red.
  const Image f = falseColourDifference(a, b, 1.0 / 3.0);
  EXPECT_NEAR(f.pixels[0], 1.0f, 1e-6);
  EXPECT_NEAR(f.pixels[1], 0.0f, 1e-6);
  EXPECT_NEAR(f.pixels[2], 0.0f, 1e-6);
  // No difference at all: black, whatever the scale.
  EXPECT_EQ(falseColourDifference(a, a, 0.0).pixels[0], 0.0f);
}

TEST(ImageMetrics, MaterialLayerIsReadFromAnExr) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("eyetooth-metrics-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "frame.exr").string();
  const Image beauty = constant(3, 2, 0.5f, 0.25f, 0.125f);
  Image ids(3, 2, 1);
  for (size_t i = 0; i < ids.pixels.size(); ++i) ids.pixels[i] = float(i % 3 == 0 ? 0 : ET_MATERIAL_SKIN);
  // The turntable's layout (app/export/frame_encoder.h): beauty R, G, B, A and material.R as float.
  writeExrLayers(path,
                 {{"", &beauty, {"R", "G", "B", "A"}, {0, 1, 2, 3}, false}, {"material", &ids, {"R"}, {0}, true}});
  const std::optional<Image> m = readImageChannel(path, "material.R");
  ASSERT_TRUE(m);
  EXPECT_EQ(m->channels, 1);
  EXPECT_EQ(m->pixels, ids.pixels);
  EXPECT_EQ(materialIdAt(*m, 1, 0), ET_MATERIAL_SKIN);
  EXPECT_FALSE(readImageChannel(path, "depth.Z"));
  EXPECT_EQ(readImage(path).pixels, beauty.pixels);  // the beauty is still just R, G, B, A
  fs::remove_all(dir);
}
