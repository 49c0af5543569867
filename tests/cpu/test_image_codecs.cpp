// The image readers and writers eyetooth uses without OIIO (render/core/image_read.h): PNG
// through libpng, EXR through OpenEXR, and the supersample filter (render/core/image_filter.h).
// OIIO, which the tests link, writes the inputs and is the independent oracle for what they read.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "render/core/atomic_file.h"
#include "tests/test_files.h"
#include "render/core/exr_writer.h"
#include "render/core/image.h"
#include "render/core/image_filter.h"
#include "render/core/image_read.h"
#include "render/core/mesh_import_internal.h"
#include "render/core/png_codec.h"

namespace fs = std::filesystem;
using namespace eyetooth;
using eyetooth::testing::thrown;

namespace {
// This file's temporary folders (tests/test_files.h).
struct TempDir : eyetooth::testing::TempDir {
  TempDir() : eyetooth::testing::TempDir("codecs") {}
};
}  // namespace

namespace {

Image randomImage(int w, int h, int c, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  Image img(w, h, c);
  for (float& x : img.pixels) x = u(rng);
  return img;
}

// Writes `px` (w x h x c floats) with OIIO as `type` into `path`; extra attributes by name.
void writeWithOiio(const std::string& path, int w, int h, int c, OIIO::TypeDesc type, const std::vector<float>& px,
                   int tile = 0, int originX = 0, int originY = 0) {
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out) << OIIO::geterror();
  OIIO::ImageSpec spec(w, h, c, type);
  spec.x = originX;
  spec.y = originY;
  if (tile) spec.tile_width = spec.tile_height = tile;
  spec.attribute("oiio:UnassociatedAlpha", 1);  // store the values given (PNG alpha is unassociated)
  ASSERT_TRUE(out->open(path, spec) && out->write_image(OIIO::TypeDesc::FLOAT, px.data()) && out->close())
      << out->geterror();
}

std::vector<std::string> pngChunks(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::vector<char> d((std::istreambuf_iterator<char>(f)), {});
  std::vector<std::string> chunks;
  for (size_t i = 8; i + 8 <= d.size();) {
    const uint32_t n = (uint32_t(uint8_t(d[i])) << 24) | (uint32_t(uint8_t(d[i + 1])) << 16) |
                       (uint32_t(uint8_t(d[i + 2])) << 8) | uint32_t(uint8_t(d[i + 3]));
    chunks.emplace_back(&d[i + 4], 4);
    i += 12 + n;
  }
  return chunks;
}

}  // namespace

TEST(PngCodec, WritesEightBitSrgbThatOiioReadsBackExactly) {
  TempDir t;
  for (int c : {3, 4}) {
    const Image img = randomImage(37, 21, c, 7u + unsigned(c));
    const std::string p = t / ("rt" + std::to_string(c) + ".png");
    writeImage(p, img);
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);  // as stored: PNG alpha is not premultiplied
    auto in = OIIO::ImageInput::open(p, &config);
    ASSERT_TRUE(in);
    ASSERT_EQ(in->spec().nchannels, c);
    EXPECT_EQ(in->spec().format, OIIO::TypeDesc::UINT8);
    std::vector<unsigned char> got(img.pixels.size());
    ASSERT_TRUE(in->read_image(0, 0, 0, c, OIIO::TypeDesc::UINT8, got.data()));
    for (size_t i = 0; i < got.size(); ++i)
      ASSERT_EQ(int(got[i]), int(std::lround(img.pixels[i] * 255.0f))) << "sample " << i << " of " << c << " channels";
    // Tagged sRGB the standard way: sRGB with its gAMA and cHRM fallbacks, before the pixels.
    const auto chunks = pngChunks(p);
    ASSERT_GE(chunks.size(), 5u);
    EXPECT_EQ(chunks.front(), "IHDR");
    EXPECT_EQ(chunks.back(), "IEND");
    for (const char* k : {"sRGB", "gAMA", "cHRM"})
      EXPECT_LT(std::find(chunks.begin(), chunks.end(), k), std::find(chunks.begin(), chunks.end(), "IDAT")) << k;
  }
}

TEST(PngCodec, ClampsRoundsAndNeverWritesNan) {
  Image img(4, 1, 1);
  img.pixels = {-1.0f, std::nanf(""), 0.5f / 255.0f + 1e-4f, 7.0f};
  std::vector<unsigned char> bytes;
  ASSERT_EQ(encodePng(img, 1, bytes), "");
  std::unique_ptr<imageio::Input> in;
  ASSERT_EQ(imageio::open("png", "memory.png", bytes.data(), bytes.size(), in), "");
  ASSERT_EQ(in->header().channels, std::vector<std::string>{"Y"});
  std::vector<float> v(4);
  ASSERT_EQ(in->read(0, 1, {0}, v.data()), "");
  EXPECT_EQ(v, (std::vector<float>{0.0f, 0.0f, 1.0f / 255.0f, 1.0f}));
  EXPECT_NE(encodePng(img, 5, bytes), "");
  EXPECT_NE(encodePng(Image(), 3, bytes), "");
}

TEST(PngCodec, ReadsWhatOiioWritesAtEightAndSixteenBits) {
  TempDir t;
  for (auto [type, levels] : {std::pair{OIIO::TypeDesc::UINT8, 255.0f}, std::pair{OIIO::TypeDesc::UINT16, 65535.0f}})
    for (int c : {1, 2, 3, 4}) {
      const Image src = randomImage(19, 11, c, 100u + unsigned(c));
      std::vector<float> q(src.pixels.begin(), src.pixels.end());  // what the file can hold
      for (float& x : q) x = std::round(x * levels) / levels;
      const std::string p = t / ("in" + std::to_string(c) + "_" + std::to_string(int(levels)) + ".png");
      writeWithOiio(p, src.width, src.height, c, type, q);
      const Image img = readImage(p);
      ASSERT_EQ(img.channels, 4);
      ASSERT_EQ(img.width, 19);
      for (size_t px = 0; px < size_t(19 * 11); ++px)
        for (int k = 0; k < 4; ++k) {
          // grey to RGB; alpha from a 2- or 4-channel file, else 1
          const int from = c >= 3 ? (k < 3 ? k : (c == 4 ? 3 : -1)) : (k < 3 ? 0 : (c == 2 ? 1 : -1));
          const float want = from < 0 ? 1.0f : q[px * size_t(c) + size_t(from)];
          ASSERT_NEAR(img.pixels[px * 4 + size_t(k)], want, 1e-6f) << p << " pixel " << px << " channel " << k;
        }
    }
}

TEST(PngCodec, TruncatedAndFakeFilesAreRefusedNamingThem) {
  TempDir t;
  const std::string good = t / "good.png";
  writeImage(good, randomImage(64, 64, 3, 1u));
  std::ifstream f(good, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(f)), {});
  const std::string cut = t / "cut.png";
  writeFileAtomically(cut, bytes.substr(0, bytes.size() / 2));
  const std::string e = thrown([&] { readImage(cut); });
  EXPECT_NE(e.find("'" + cut + "': truncated or corrupt image"), std::string::npos) << e;
  const std::string fake = t / "fake.png";
  writeFileAtomically(fake, std::string("GIF89a not a png at all"));
  const std::string e2 = thrown([&] { readImage(fake); });
  EXPECT_NE(e2.find("'" + fake + "': cannot read image: not a valid png file"), std::string::npos) << e2;
  // The header alone is checked against the limit before any row is decoded.
  const std::string e3 = thrown([&] { readImage(good, 32); });
  EXPECT_NE(e3.find("image is 64x64, larger than the limit 32x32"), std::string::npos) << e3;
  // A frame validation decodes every row of a PNG.
  EXPECT_EQ(validateImageFile(good, 64, 64, {"R", "G", "B"}), "");
  EXPECT_EQ(validateImageFile(cut, 64, 64, {"R", "G", "B"}), "truncated or corrupt pixels");
}

TEST(ExrReader, ReadsTiledFilesAndDataWindowsAsOiioWritesThem) {
  TempDir t;
  const Image src = randomImage(23, 17, 4, 9u);
  for (int tile : {0, 16}) {
    const std::string p = t / ("w" + std::to_string(tile) + ".exr");
    writeWithOiio(p, src.width, src.height, 4, OIIO::TypeDesc::FLOAT, std::vector<float>(src.pixels.begin(), src.pixels.end()), tile, -5, 3);
    const Image img = readImage(p);
    ASSERT_EQ(img.width, 23);
    ASSERT_EQ(img.height, 17);
    EXPECT_EQ(img.pixels, src.pixels) << p;  // float EXR: bit for bit
    ImageFileInfo info;
    EXPECT_EQ(validateImageFile(p, 23, 17, {"R", "A"}, &info), "");
    EXPECT_EQ(info.channels, (std::vector<std::string>{"A", "B", "G", "R"}));  // as OpenEXR sorts them
  }
}

TEST(ExrReader, LayersAndEmbeddedBytesRead) {
  TempDir t;
  const Image rgba = randomImage(8, 6, 4, 3u), z = randomImage(8, 6, 1, 4u);
  const std::string p = t / "layers.exr";
  writeExrLayers(p, {{"", &rgba, {"R", "G", "B", "A"}, {0, 1, 2, 3}, true}, {"depth", &z, {"Z"}, {0}, true}});
  const auto depth = readImageChannel(p, "depth.Z");
  ASSERT_TRUE(depth);
  EXPECT_EQ(depth->pixels, z.pixels);
  EXPECT_FALSE(readImageChannel(p, "normal.X"));
  EXPECT_EQ(readImage(p).pixels, rgba.pixels);
  // The same bytes from memory (an EXR embedded in a glb).
  std::ifstream f(p, std::ios::binary);
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(f)), {});
  Image mem;
  std::string why;
  ASSERT_TRUE(meshio::decodeImageMemory(bytes.data(), bytes.size(), mem, why)) << why;
  EXPECT_EQ(mem.pixels, rgba.pixels);
  // Cut short in memory: refused, never read past the end.
  EXPECT_FALSE(meshio::decodeImageMemory(bytes.data(), bytes.size() / 2, mem, why));
  EXPECT_NE(why.find("truncated or corrupt image"), std::string::npos) << why;
}

TEST(ImageFilter, BlackmanHarrisWindowIsOneAtTheCentreAndZeroAtItsEdges) {
  EXPECT_NEAR(blackmanHarris(0.0f), 1.0f, 1e-6f);
  EXPECT_NEAR(blackmanHarris(1.5f - 1e-4f), 0.0f, 1e-4f);
  EXPECT_EQ(blackmanHarris(1.5f), 0.0f);
  EXPECT_EQ(blackmanHarris(-2.0f), 0.0f);
  EXPECT_FLOAT_EQ(blackmanHarris(0.4f), blackmanHarris(-0.4f));
  for (float x = 0.0f; x < 1.5f; x += 0.1f) EXPECT_GE(blackmanHarris(x), blackmanHarris(x + 0.1f)) << x;
}

TEST(ImageFilter, KeepsConstantsAndEnergyAndNeverRings) {
  Image flat(40, 30, 3);
  for (size_t i = 0; i < flat.pixels.size(); ++i) flat.pixels[i] = float(i % 3) * 0.25f + 0.1f;
  const Image down = resizeBlackmanHarris(flat, 20, 15);
  for (size_t i = 0; i < down.pixels.size(); ++i) ASSERT_NEAR(down.pixels[i], float(i % 3) * 0.25f + 0.1f, 1e-6f);
  // A hard edge stays within its two values (the window is positive: no ringing).
  Image edge(64, 8, 1);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 64; ++x) edge.at(x, y)[0] = x < 31 ? 0.0f : 10.0f;
  const Image e2 = resizeBlackmanHarris(edge, 32, 4);
  for (float v : e2.pixels) EXPECT_TRUE(v >= 0.0f && v <= 10.0f) << v;
  // The mean is kept away from the borders: a random image's downsample has its mean.
  const Image r = randomImage(128, 128, 1, 5u), rd = resizeBlackmanHarris(r, 64, 64);
  double a = 0, b = 0;
  for (float v : r.pixels) a += v;
  for (float v : rd.pixels) b += v;
  EXPECT_NEAR(a / r.pixels.size(), b / rd.pixels.size(), 2e-3);
  EXPECT_EQ(resizeBlackmanHarris(r, 128, 128).pixels, r.pixels);
}

TEST(ImageFilter, AgreesWithOiiosBlackmanHarrisResizeAwayFromTheBorder) {
  // The filter that replaced OIIO's resize on the supersample path: same window and width.
  const Image src = randomImage(96, 64, 3, 11u);
  for (int s : {2, 3}) {
    const int w = 96 / s, h = 64 / s;
    const Image ours = resizeBlackmanHarris(src, w, h);
    OIIO::ImageBuf in(OIIO::ImageSpec(96, 64, 3, OIIO::TypeDesc::FLOAT), const_cast<float*>(src.pixels.data()));
    OIIO::ImageBuf out(OIIO::ImageSpec(w, h, 3, OIIO::TypeDesc::FLOAT));
    ASSERT_TRUE(OIIO::ImageBufAlgo::resize(out, in, "blackman-harris", kResampleFilterWidth, OIIO::ROI(), 1));
    double worst = 0;
    for (int y = 2; y < h - 2; ++y)
      for (int x = 2; x < w - 2; ++x)
        for (int c = 0; c < 3; ++c) worst = std::max(worst, double(std::fabs(ours.at(x, y)[c] - out.getchannel(x, y, 0, c))));
    // Same window and support, but OIIO samples the filter at its own offsets and in its own
    // order of summation; 2e-3 (half an 8-bit step) is what that may move a value in [0,1].
    EXPECT_LT(worst, 2e-3) << "supersample " << s;
  }
}
