// EXR files as a compositor expects them (issue #15 item 11): the header (chromaticities,
// camera matrices, no capture date), the premultiplied beauty's alpha, depth +inf on the
// background. Read back with OpenEXR itself, not with the library that wrote them.
#include <gtest/gtest.h>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <Imath/half.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "app/export/frame_encoder.h"
#include "render/core/atomic_file.h"
#include "render/core/camera.h"
#include "render/core/exr_writer.h"
#include "render/core/image.h"
#include "render/core/params.h"
#include "render/core/shading.h"
#include "render/gl/readback_convert.h"

namespace fs = std::filesystem;

namespace eyetooth {
namespace {

std::string tempPath(const std::string& name) {
  const fs::path dir = fs::path(EYETOOTH_TEST_OUTPUT_DIR) / "frame_exr";
  fs::create_directories(dir);
  return (dir / name).string();
}

std::vector<float> readChannel(const std::string& path, const std::string& channel, int& w, int& h) {
  Imf::InputFile file(path.c_str());
  const Imath::Box2i dw = file.header().dataWindow();
  w = dw.max.x - dw.min.x + 1;
  h = dw.max.y - dw.min.y + 1;
  std::vector<float> v(size_t(w) * h, -1.0f);
  Imf::FrameBuffer fb;
  fb.insert(channel, Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(v.data()), sizeof(float), sizeof(float) * w));
  file.setFrameBuffer(fb);
  file.readPixels(dw.min.y, dw.max.y);
  return v;
}

// A 4x2 frame: the left half covered (alpha 1), the right half background with a glow.
Image beautyImage() {
  Image img(4, 2, 4);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) {
      float* p = img.at(x, y);
      const bool covered = x < 2;
      p[0] = covered ? 0.5f : 0.25f;  // 0.25: light spilled onto the background (bloom)
      p[1] = 0.125f;
      p[2] = std::numeric_limits<float>::quiet_NaN();
      p[3] = covered ? 1.0f : 0.0f;
    }
  return img;
}

Image depthImage() {
  Image img(4, 2, 4);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) {
      img.at(x, y)[0] = x < 2 ? 470.0f + float(x) : 0.0f;
      img.at(x, y)[3] = x < 2 ? 1.0f : 0.0f;
    }
  return img;
}

TEST(ExrWriter, HeaderHasChromaticitiesAndNoCaptureDate) {
  Image img(3, 2, 3);
  for (float& v : img.pixels) v = 0.5f;
  const std::string path = tempPath("plain.exr");
  writeExrLayers(path, {{"", &img, {"R", "G", "B"}, {0, 1, 2}, false}});
  Imf::InputFile file(path.c_str());
  const Imf::Header& h = file.header();
  EXPECT_EQ(h.findTypedAttribute<Imf::StringAttribute>("capDate"), nullptr) << "no (empty or clock) capture date";
  ASSERT_TRUE(Imf::hasChromaticities(h));
  const Imf::Chromaticities c = Imf::chromaticities(h);
  EXPECT_NEAR(c.red.x, 0.64f, 1e-6f);
  EXPECT_NEAR(c.green.y, 0.60f, 1e-6f);
  EXPECT_NEAR(c.blue.x, 0.15f, 1e-6f);
  EXPECT_NEAR(c.white.x, 0.3127f, 1e-6f);
  EXPECT_NEAR(c.white.y, 0.3290f, 1e-6f);
  EXPECT_FALSE(Imf::hasWorldToCamera(h)) << "no camera was given";
  EXPECT_EQ(h.channels().findChannel("R")->type, Imf::HALF);
}

TEST(ExrWriter, SameImageGivesTheSameBytes) {
  Image img(5, 3, 4);
  for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = float(i) * 0.1f;
  const std::string a = tempPath("same_a.exr"), b = tempPath("same_b.exr");
  writeExrLayers(a, {{"", &img, {"R", "G", "B", "A"}, {0, 1, 2, 3}, false}});
  writeExrLayers(b, {{"", &img, {"R", "G", "B", "A"}, {0, 1, 2, 3}, false}});
  EXPECT_EQ(readFile(a), readFile(b));
}

TEST(ExrWriter, InfinityOnlyWhereALayerAllowsItAndNeverNaN) {
  Image img(3, 1, 1);
  img.pixels = {std::numeric_limits<float>::infinity(), std::numeric_limits<float>::quiet_NaN(),
                -std::numeric_limits<float>::infinity()};
  const std::string path = tempPath("inf.exr");
  writeExrLayers(path, {{"depth", &img, {"Z"}, {0}, true, true}, {"plain", &img, {"Y"}, {0}, true, false}});
  int w = 0, h = 0;
  const std::vector<float> z = readChannel(path, "depth.Z", w, h), p = readChannel(path, "plain.Y", w, h);
  EXPECT_TRUE(std::isinf(z[0]) && z[0] > 0);
  EXPECT_EQ(z[1], 0.0f);
  EXPECT_EQ(z[2], 0.0f);
  for (float v : p) EXPECT_EQ(v, 0.0f);
}

ExrWriteOptions compression(const std::string& name) {
  ExrWriteOptions o;
  o.compression = name;
  return o;
}

TEST(ExrWriter, CompressionLevelsAndBadNames) {
  Image img(2, 2, 1);
  const std::string path = tempPath("level.exr");
  EXPECT_NO_THROW(writeExrLayers(path, {{"", &img, {"Y"}, {0}, false}}, compression("dwaa:45")));
  EXPECT_EQ(Imf::InputFile(path.c_str()).header().compression(), Imf::DWAA_COMPRESSION);
  EXPECT_NO_THROW(writeExrLayers(path, {{"", &img, {"Y"}, {0}, false}}, compression("zip:9")));
  EXPECT_THROW(writeExrLayers(path, {{"", &img, {"Y"}, {0}, false}}, compression("zip:x")), std::runtime_error);
  EXPECT_THROW(writeExrLayers(path, {{"", &img, {"Y"}, {0}, false}}, compression("lzw")), std::runtime_error);
}

TEST(ExrWriter, WriteImageUsesTheSameWriter) {
  Image img(2, 2, 4);
  const std::string path = tempPath("write_image.exr");
  writeImage(path, img);
  Imf::InputFile file(path.c_str());
  EXPECT_EQ(file.header().findTypedAttribute<Imf::StringAttribute>("capDate"), nullptr);
  EXPECT_TRUE(Imf::hasChromaticities(file.header()));
  EXPECT_NE(file.header().channels().findChannel("A"), nullptr);
}

TEST(FrameExr, OpaqueBeautyHasAlphaOneEverywhere) {
  const Look look;
  const std::string path = tempPath("opaque.exr");
  writeFrameExr(path, beautyImage(), {{Aov::Depth, depthImage()}}, look, {});
  int w = 0, h = 0;
  const std::vector<float> a = readChannel(path, "A", w, h), r = readChannel(path, "R", w, h);
  ASSERT_EQ(w, 4);
  for (float v : a) EXPECT_EQ(v, 1.0f) << "the background is drawn: opaque";
  EXPECT_EQ(r[0], 0.5f);
  EXPECT_EQ(r[3], 0.25f) << "the background's own colour stays";
  EXPECT_EQ(readChannel(path, "B", w, h)[0], 0.0f) << "NaN is never written";
}

TEST(FrameExr, TransparentBeautyIsPremultipliedWithNothingBehindTheScene) {
  const Look look;
  FrameExrOptions o;
  o.transparent = true;
  const std::string path = tempPath("transparent.exr");
  writeFrameExr(path, beautyImage(), {}, look, o);
  int w = 0, h = 0;
  const std::vector<float> a = readChannel(path, "A", w, h), r = readChannel(path, "R", w, h),
                           g = readChannel(path, "G", w, h);
  for (int i = 0; i < w * h; ++i) {
    const bool covered = i % 4 < 2;
    EXPECT_EQ(a[size_t(i)], covered ? 1.0f : 0.0f) << i;
    EXPECT_EQ(r[size_t(i)], covered ? 0.5f : 0.0f) << i;
    EXPECT_EQ(g[size_t(i)], covered ? 0.125f : 0.0f) << i;
  }
}

TEST(FrameExr, DepthIsInfiniteOnTheBackground) {
  const Look look;
  const std::string path = tempPath("depth.exr");
  writeFrameExr(path, beautyImage(), {{Aov::Depth, depthImage()}}, look, {});
  int w = 0, h = 0;
  const std::vector<float> z = readChannel(path, "depth.Z", w, h);
  EXPECT_EQ(z[0], 470.0f);
  EXPECT_EQ(z[1], 471.0f);
  EXPECT_TRUE(std::isinf(z[2]) && z[2] > 0) << z[2];
  EXPECT_TRUE(std::isinf(z[7]) && z[7] > 0) << z[7];
  EXPECT_EQ(Imf::InputFile(path.c_str()).header().channels().findChannel("depth.Z")->type, Imf::FLOAT);
}

// The layout's pixel types (docs/TURNTABLE.md): the normal is half, as the renderer's RGBA16F
// target holds it, so a raster frame's normals come back exactly; depth (a linearized 32-bit
// depth buffer) and the material id are float.
TEST(FrameExr, NormalIsHalfDepthAndMaterialAreFloat) {
  const Look look;
  Image normal(4, 2, 4), material(4, 2, 4);
  const float n[4] = {-0.70703125f, 0.0009765625f, 0.99951171875f, -1.0f};  // half-representable
  for (int i = 0; i < 8; ++i) {
    normal.pixels[size_t(i) * 4 + 0] = n[i % 4];
    normal.pixels[size_t(i) * 4 + 1] = -n[(i + 1) % 4];
    normal.pixels[size_t(i) * 4 + 2] = n[(i + 2) % 4];
    normal.pixels[size_t(i) * 4 + 3] = 1.0f;
    material.pixels[size_t(i) * 4] = float(i);  // 0 (background) .. 7
    material.pixels[size_t(i) * 4 + 3] = 1.0f;
  }
  const std::string path = tempPath("types.exr");
  writeFrameExr(path, beautyImage(), {{Aov::Normal, normal}, {Aov::Depth, depthImage()}, {Aov::MaterialId, material}},
                look, {});
  Imf::InputFile file(path.c_str());
  const Imf::ChannelList& ch = file.header().channels();
  for (const char* c : {"normal.X", "normal.Y", "normal.Z", "material.R", "depth.Z"}) {
    ASSERT_NE(ch.findChannel(c), nullptr) << c;
    EXPECT_EQ(ch.findChannel(c)->type, c[0] == 'n' ? Imf::HALF : Imf::FLOAT) << c;
  }
  int w = 0, h = 0;
  const std::vector<float> x = readChannel(path, "normal.X", w, h), y = readChannel(path, "normal.Y", w, h),
                           z = readChannel(path, "normal.Z", w, h), m = readChannel(path, "material.R", w, h);
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(x[size_t(i)], n[i % 4]) << i;
    EXPECT_EQ(y[size_t(i)], -n[(i + 1) % 4]) << i;
    EXPECT_EQ(z[size_t(i)], n[(i + 2) % 4]) << i;
    EXPECT_EQ(m[size_t(i)], float(i)) << i;
  }
}

TEST(FrameExr, HeaderCarriesTheCamera) {
  Look look;
  look.setV3(P::camera_position, glm::vec3(30.0f, 10.0f, 400.0f));
  look.setV3(P::camera_target, glm::vec3(0.0f, 5.0f, 0.0f));
  const std::string path = tempPath("camera.exr");
  writeFrameExr(path, beautyImage(), {}, look, {});
  Imf::InputFile file(path.c_str());
  ASSERT_TRUE(Imf::hasWorldToCamera(file.header()));
  ASSERT_TRUE(Imf::hasWorldToNDC(file.header()));
  const Imath::M44f v = Imf::worldToCamera(file.header()), ndc = Imf::worldToNDC(file.header());
  // Imath multiplies row vectors: the camera's position goes to the origin, its target onto
  // the -Z axis at the distance between them, and into the middle of the NDC square.
  const Imath::V3f eye(30.0f, 10.0f, 400.0f), target(0.0f, 5.0f, 0.0f);
  const Imath::V3f e = eye * v, t = target * v;
  EXPECT_NEAR(e.length(), 0.0f, 1e-3f);
  EXPECT_NEAR(t.x, 0.0f, 1e-3f);
  EXPECT_NEAR(t.y, 0.0f, 1e-3f);
  EXPECT_NEAR(-t.z, (eye - target).length(), 1e-2f);
  Imath::V3f n;
  ndc.multVecMatrix(target, n);  // with the divide by w
  EXPECT_NEAR(n.x, 0.0f, 1e-4f);
  EXPECT_NEAR(n.y, 0.0f, 1e-4f);
  EXPECT_GT(n.z, -1.0f);
  EXPECT_LT(n.z, 1.0f);
  EXPECT_EQ(file.header().findTypedAttribute<Imf::StringAttribute>("capDate"), nullptr);
  const auto* sw = file.header().findTypedAttribute<Imf::StringAttribute>("Software");
  ASSERT_NE(sw, nullptr);
  EXPECT_EQ(sw->value().rfind("eyetooth ", 0), 0u);
}

TEST(FrameDisplay, TransparentPngColourIsStraightAlphaInLinearLight) {
  // A half-covered pixel of a premultiplied render: linear 0.25 at alpha 0.5 is a surface of 0.5.
  Image d(3, 1, 4);
  const float half = float(shading::srgbEncode(0.25));
  d.pixels = {half, half, half, 0.5f,  0.7f, 0.2f, 0.1f, 1.0f,  0.3f, 0.3f, 0.3f, 0.0f};
  straightenDisplayAlpha(d);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(d.pixels[size_t(c)], float(shading::srgbEncode(0.5)), 1e-6f);
  EXPECT_FLOAT_EQ(d.pixels[3], 0.5f);
  EXPECT_EQ(std::vector<float>(d.pixels.begin() + 4, d.pixels.begin() + 8), (std::vector<float>{0.7f, 0.2f, 0.1f, 1.0f}));
  EXPECT_EQ(std::vector<float>(d.pixels.begin() + 8, d.pixels.end()), (std::vector<float>{0.0f, 0.0f, 0.0f, 0.0f}));
}


// The exporter's raw path (encodeRawFrame: the frame's files straight from the readback buffers)
// against the Image path the synchronous exporter takes (readback_convert.h's conversions, then
// writeFrameExr and writeImage), byte for byte, on buffers made to hit every case: NaN, ±inf,
// -0, values that overflow half once exposed, colour where alpha is 0, negative alpha, depth 1
// (background) and NaN depth. The CLI test compares rendered frames, which hold few of these.
TEST(FrameEncoder, RawPathWritesTheImagePathsBytes) {
  const int w = 7, h = 5;
  const size_t n = size_t(w) * h;
  const uint16_t special[] = {0x7e00 /* NaN */, 0x7c00 /* +inf */, 0xfc00 /* -inf */, 0x8000 /* -0 */,
                              0x7bff /* 65504 */, 0x0001 /* smallest subnormal */, 0xbc00 /* -1 */, 0x0000};
  auto halfBuffer = [&](int channels, int seed) {
    std::vector<unsigned char> raw(n * size_t(channels) * 2);
    auto* b = reinterpret_cast<uint16_t*>(raw.data());
    for (size_t i = 0; i < n * size_t(channels); ++i)
      b[i] = i % 5 == 0 ? special[(i / 5 + size_t(seed)) % 8] : Imath::half(0.37f * float((i * 7 + size_t(seed)) % 23) - 2.0f).bits();
    return raw;
  };
  std::vector<std::vector<unsigned char>> raw = {halfBuffer(4, 1), {}, halfBuffer(4, 2), halfBuffer(4, 3),
                                                 halfBuffer(1, 4), halfBuffer(4, 5), {}};
  raw[1].resize(n * 4);  // display RGBA8
  for (size_t i = 0; i < raw[1].size(); ++i) raw[1][i] = (unsigned char)(i * 37 % 256);
  raw[6].resize(n * 4);  // depth
  auto* z = reinterpret_cast<float*>(raw[6].data());
  for (size_t p = 0; p < n; ++p) z[p] = p % 4 == 0 ? 1.0f : p % 9 == 0 ? std::nanf("") : 0.2f + 0.7f * float(p) / float(n);
  ReadbackPlan plan;
  plan.sources = {{1, GL_RGBA, GL_HALF_FLOAT, w, h, 8}, {2, GL_RGBA, GL_UNSIGNED_BYTE, w, h, 4},
                  {3, GL_RGBA, GL_HALF_FLOAT, w, h, 8}, {4, GL_RGBA, GL_HALF_FLOAT, w, h, 8},
                  {5, GL_RED, GL_HALF_FLOAT, w, h, 2},  {6, GL_RGBA, GL_HALF_FLOAT, w, h, 8},
                  {7, GL_DEPTH_COMPONENT, GL_FLOAT, w, h, 4}};
  const std::vector<Aov> aovs = {Aov::Diffuse, Aov::Specular, Aov::Ao, Aov::Normal, Aov::Depth, Aov::MaterialId};
  plan.items = {{RawKind::Linear, Aov::Depth, 0}, {RawKind::Display, Aov::Depth, 1}, {RawKind::Aov, Aov::Diffuse, 2},
                {RawKind::Aov, Aov::Specular, 3}, {RawKind::Aov, Aov::Ao, 4},          {RawKind::Aov, Aov::Normal, 5},
                {RawKind::Aov, Aov::Depth, 6},    {RawKind::Aov, Aov::MaterialId, 5}};
  Look look;
  look.setF(P::post_exposure, 3.0f);  // × 8: 65504 and its neighbours overflow half

  for (bool transparent : {false, true}) {
    SCOPED_TRACE(transparent ? "transparent" : "opaque");
    const std::string dir = tempPath(transparent ? "raw_t" : "raw_o");
    fs::create_directories(dir);
    auto settings = [&](const std::string& tag) {
      EncodeSettings es;
      es.width = w;
      es.height = h;
      es.transparent = transparent;
      FramePattern exr, png;
      EXPECT_EQ(exr.parse(dir + "/" + tag + "_####.exr"), "");
      EXPECT_EQ(png.parse(dir + "/" + tag + "_####.png"), "");
      es.outputs = {exr};
      if (!transparent) es.outputs.push_back(png);  // a transparent PNG takes the Image path
      return es;
    };
    FrameJob fast;
    fast.frame = 3;
    fast.look = look;
    fast.renderWidth = w;
    fast.renderHeight = h;
    fast.plan = plan;
    fast.raw = raw;
    fast.aovOrder = aovs;
    fast.needLinear = true;
    fast.needDisplay = !transparent;
    FrameJob slow = fast;  // the synchronous exporter's job: converted images, no raw buffers
    slow.plan = {};
    slow.raw.clear();
    slow.linear = linearFromRaw(raw[0], plan.sources[0], look);
    if (!transparent) slow.display = displayFromRaw(raw[1], w, h);
    for (const RawItem& it : plan.items)
      if (it.kind == RawKind::Aov) slow.aovs.emplace_back(it.aov, aovFromRaw(it.aov, raw[size_t(it.buffer)], plan.sources[size_t(it.buffer)], look));
    const EncodedFrame a = encodeFrame(fast, settings("fast")), b = encodeFrame(slow, settings("slow"));
    ASSERT_EQ(a.files.size(), b.files.size());
    for (size_t k = 0; k < a.files.size(); ++k)
      EXPECT_EQ(readFile(a.files[k], size_t(1) << 24), readFile(b.files[k], size_t(1) << 24)) << a.files[k];
  }
}

}  // namespace
}  // namespace eyetooth
