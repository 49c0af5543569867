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

// encodePng8 is our own PNG writer (chunks, the "Up" filter, libdeflate): every colour type, the
// RGBA rows written as RGB, rows that differ from the one above (the filter's input) and rows
// that repeat, each chunk's CRC-32 (libpng only warns about a bad one in an ancillary chunk, and
// the reader here ignores warnings), and a stream that compresses what is compressible.
TEST(PngCodec, OwnWriterRoundTripsEveryLayoutWithValidChunks) {
  TempDir t;
  auto u32 = [](const std::vector<unsigned char>& b, size_t i) {
    return (uint32_t(b[i]) << 24) | (uint32_t(b[i + 1]) << 16) | (uint32_t(b[i + 2]) << 8) | uint32_t(b[i + 3]);
  };
  const int w = 53, h = 29;
  for (auto [in, c] : {std::pair{1, 1}, std::pair{2, 2}, std::pair{3, 3}, std::pair{4, 4}, std::pair{4, 3}}) {
    std::mt19937 rng(unsigned(17 * in + c));
    std::vector<unsigned char> px(size_t(w * h * in));
    for (size_t i = 0; i < px.size(); ++i) px[i] = (unsigned char)rng();
    // Rows 10..14 the same as row 9: the filter's output there is all zero.
    for (int y = 10; y < 15; ++y) std::copy_n(&px[size_t(9 * w * in)], size_t(w * in), &px[size_t(y * w * in)]);
    std::vector<const unsigned char*> rows(h);
    for (int y = 0; y < h; ++y) rows[size_t(y)] = &px[size_t(y * w * in)];
    std::vector<unsigned char> bytes;
    ASSERT_EQ(encodePng8(rows.data(), w, h, in, c, bytes), "") << in << " -> " << c;
    // Chunks: lengths, types in order, CRCs over type and data (an independent CRC-32 here).
    std::vector<std::string> types;
    size_t i = 8;
    for (; i + 12 <= bytes.size(); ) {
      const uint32_t n = u32(bytes, i);
      ASSERT_LE(i + 12 + n, bytes.size());
      uint32_t crc = 0xffffffffu;
      for (size_t k = i + 4; k < i + 8 + n; ++k) {
        crc ^= bytes[k];
        for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
      }
      types.emplace_back(reinterpret_cast<const char*>(&bytes[i + 4]), 4);
      EXPECT_EQ(u32(bytes, i + 8 + n), ~crc) << types.back();
      // sRGB's rendering intent perceptual, gAMA 1/2.2, cHRM the sRGB primaries and D65 (x 100000).
      if (types.back() == "sRGB") EXPECT_TRUE(n == 1 && bytes[i + 8] == 0);
      if (types.back() == "gAMA") EXPECT_TRUE(n == 4 && u32(bytes, i + 8) == 45455u);
      if (types.back() == "cHRM") {
        ASSERT_EQ(n, 32u);
        const uint32_t want[8] = {31270, 32900, 64000, 33000, 30000, 60000, 15000, 6000};
        for (int k = 0; k < 8; ++k) EXPECT_EQ(u32(bytes, i + 8 + 4 * size_t(k)), want[k]) << "cHRM value " << k;
      }
      i += 12 + n;
    }
    EXPECT_EQ(i, bytes.size());
    EXPECT_EQ(types, (std::vector<std::string>{"IHDR", "sRGB", "gAMA", "cHRM", "IDAT", "IEND"}));
    // Pixels: through OIIO (an independent reader) and through ours.
    const std::string path = t / ("own" + std::to_string(in) + std::to_string(c) + ".png");
    {
      std::ofstream f(path, std::ios::binary);
      f.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    }
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto oiio = OIIO::ImageInput::open(path, &config);
    ASSERT_TRUE(oiio) << OIIO::geterror();
    ASSERT_EQ(oiio->spec().nchannels, c);
    std::vector<unsigned char> got(size_t(w * h * c));
    ASSERT_TRUE(oiio->read_image(0, 0, 0, c, OIIO::TypeDesc::UINT8, got.data()));
    std::unique_ptr<imageio::Input> ours;
    ASSERT_EQ(imageio::open("png", path, bytes.data(), bytes.size(), ours), "");
    std::vector<int> all;
    for (int k = 0; k < c; ++k) all.push_back(k);
    std::vector<float> v(size_t(w * h * c));
    ASSERT_EQ(ours->read(0, h, all, v.data()), "");
    for (size_t p = 0; p < size_t(w * h); ++p)
      for (size_t k = 0; k < size_t(c); ++k) {
        const int want = px[p * size_t(in) + k];
        ASSERT_EQ(int(got[p * size_t(c) + k]), want) << "pixel " << p << " channel " << k << ", " << in << " -> " << c;
        ASSERT_EQ(int(std::lround(v[p * size_t(c) + k] * 255.0f)), want) << "pixel " << p << " (our reader)";
      }
  }
  // Compressible input compresses: a 256x256 RGB ramp (each row the one above plus a constant).
  std::vector<unsigned char> ramp(256 * 256 * 3);
  for (size_t y = 0; y < 256; ++y)
    for (size_t x = 0; x < 256 * 3; ++x) ramp[y * 768 + x] = (unsigned char)(x / 3 + y);
  std::vector<const unsigned char*> rows(256);
  for (size_t y = 0; y < 256; ++y) rows[y] = &ramp[y * 768];
  std::vector<unsigned char> bytes;
  ASSERT_EQ(encodePng8(rows.data(), 256, 256, 3, 3, bytes), "");
  EXPECT_LT(bytes.size(), ramp.size() / 50) << "the ramp's rows should filter to repeats";
  EXPECT_NE(encodePng8(rows.data(), 256, 256, 3, 2, bytes), "");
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
