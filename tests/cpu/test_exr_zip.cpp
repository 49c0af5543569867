// The EXR writer's own scanline encoder (render/core/exr_zip.h: none, zips, zip through
// libdeflate, pixels straight from strided memory). Its files are read back by OpenEXR's reader
// and by OpenImageIO, not by anything of ours, and compared with what OpenEXR's own writer
// makes of the same pixels.
#include <gtest/gtest.h>

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenImageIO/imageio.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <random>

#include "render/core/exr_writer.h"
#include "render/core/exr_zip.h"
#include "tests/test_files.h"

namespace eyetooth {
namespace {

using testing::TempDir;

// A w×h test frame as a renderer's readback holds it: an RGBA half buffer with rows bottom-up
// (smooth colour, a flat background, a few NaN-free random texels), a float depth buffer top-down.
struct Frame {
  int w, h;
  std::vector<uint16_t> rgba;  // bottom-up rows
  std::vector<float> depth;    // top-down rows
  Frame(int w_, int h_) : w(w_), h(h_), rgba(size_t(w_) * h_ * 4), depth(size_t(w_) * h_) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const bool background = x > w / 2;
        for (int c = 0; c < 4; ++c) {
          const float v = background ? 0.05f * float(c) : float(x + 2 * y + c) / float(w + h) + 0.01f * u(rng);
          rgba[(size_t(h - 1 - y) * w + x) * 4 + c] = Imath::half(v).bits();
        }
        depth[size_t(y) * w + x] = background ? 1e9f : 3.0f + u(rng);
      }
  }
  // Pixel (x, y), y = 0 at the top, channel c, as a float.
  float colour(int x, int y, int c) const {
    Imath::half v;
    v.setBits(rgba[(size_t(h - 1 - y) * w + x) * 4 + c]);
    return float(v);
  }
  std::vector<ExrChannel> channels() const {
    std::vector<ExrChannel> out;
    const auto* top = reinterpret_cast<const unsigned char*>(rgba.data()) + size_t(h - 1) * w * 8;
    const char* names[4] = {"R", "G", "B", "normal.X"};  // the last: half memory stored as float
    for (int c = 0; c < 4; ++c)
      out.push_back({names[c], c == 3 ? ExrPixel::Float : ExrPixel::Half, ExrPixel::Half, top + 2 * c, 8,
                     -std::ptrdiff_t(w) * 8});
    out.push_back({"depth.Z", ExrPixel::Float, ExrPixel::Float, depth.data(), 4, std::ptrdiff_t(w) * 4});
    static const uint16_t one = Imath::half(1.0f).bits();
    out.push_back({"A", ExrPixel::Half, ExrPixel::Half, &one, 0, 0});  // a constant
    return out;
  }
  float expected(const std::string& name, int x, int y) const {
    if (name == "R") return colour(x, y, 0);
    if (name == "G") return colour(x, y, 1);
    if (name == "B") return colour(x, y, 2);
    if (name == "normal.X") return colour(x, y, 3);
    if (name == "depth.Z") return depth[size_t(y) * w + x];
    return 1.0f;  // A
  }
};

const std::vector<std::string> kNames = {"A", "B", "G", "R", "depth.Z", "normal.X"};

std::map<std::string, std::vector<float>> readWithOpenExr(const std::string& path, int& w, int& h,
                                                          std::map<std::string, Imf::PixelType>* types = nullptr) {
  Imf::InputFile file(path.c_str());
  const Imath::Box2i dw = file.header().dataWindow();
  w = dw.max.x - dw.min.x + 1;
  h = dw.max.y - dw.min.y + 1;
  std::map<std::string, std::vector<float>> out;
  Imf::FrameBuffer fb;
  for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it) {
    auto& v = out[it.name()];
    v.assign(size_t(w) * h, -7.0f);
    if (types) (*types)[it.name()] = it.channel().type;
    fb.insert(it.name(), Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(v.data()), sizeof(float), sizeof(float) * w));
  }
  file.setFrameBuffer(fb);
  file.readPixels(dw.min.y, dw.max.y);
  return out;
}

TEST(ExrOwnEncoder, FilesReadBackExactlyThroughOpenExrAndOiio) {
  TempDir dir("exr-zip");
  // 37×41: blocks of 16 rows end in a partial one; odd widths exercise the byte split.
  const Frame f(37, 41);
  // piz: OpenEXR's own encoder, from the same strided memory.
  for (const char* comp : {"zip", "zips", "none", "zip:1", "zip:0", "zip:9", "piz"}) {
    SCOPED_TRACE(comp);
    const std::string path = dir / (std::string("f_") + (comp[3] == ':' ? "zipl" + std::string(comp + 4) : comp) + ".exr");
    ExrWriteOptions o;
    o.compression = comp;
    o.attributes = {{"eyetooth:frame", "12"}};
    o.worldToCamera = glm::mat4(2.0f);
    writeExrChannels(path, f.w, f.h, f.channels(), o);

    int w = 0, h = 0;
    std::map<std::string, Imf::PixelType> types;
    const auto px = readWithOpenExr(path, w, h, &types);
    ASSERT_EQ(w, f.w);
    ASSERT_EQ(h, f.h);
    ASSERT_EQ(px.size(), kNames.size());
    EXPECT_EQ(types.at("normal.X"), Imf::FLOAT);
    EXPECT_EQ(types.at("R"), Imf::HALF);
    for (const std::string& n : kNames) {
      size_t bad = 0;
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) bad += px.at(n)[size_t(y) * w + x] != f.expected(n, x, y);
      EXPECT_EQ(bad, 0u) << n;
    }
    Imf::InputFile file(path.c_str());
    const auto* frame = file.header().findTypedAttribute<Imf::StringAttribute>("eyetooth:frame");
    ASSERT_NE(frame, nullptr);
    EXPECT_EQ(frame->value(), "12");
    EXPECT_TRUE(Imf::hasChromaticities(file.header()));
    ASSERT_TRUE(Imf::hasWorldToCamera(file.header()));
    EXPECT_EQ(Imf::worldToCamera(file.header())[1][1], 2.0f);
    const std::string c(comp);
    EXPECT_EQ(file.header().compression(), c == "zips"   ? Imf::ZIPS_COMPRESSION
                                           : c == "none" ? Imf::NO_COMPRESSION
                                           : c == "piz"  ? Imf::PIZ_COMPRESSION
                                                         : Imf::ZIP_COMPRESSION);

    // OpenImageIO, the independent reader the other tests use.
    auto in = OIIO::ImageInput::open(path);
    ASSERT_TRUE(in) << OIIO::geterror();
    const OIIO::ImageSpec& spec = in->spec();
    ASSERT_EQ(spec.nchannels, 6);
    std::vector<float> all(size_t(spec.width) * spec.height * 6);
    ASSERT_TRUE(in->read_image(0, 0, 0, 6, OIIO::TypeDesc::FLOAT, all.data()));
    size_t bad = 0;
    for (int c = 0; c < 6; ++c)
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
          bad += all[(size_t(y) * w + x) * 6 + c] != f.expected(spec.channelnames[c], x, y);
    EXPECT_EQ(bad, 0u);
  }
}

// The same pixels through OpenEXR's own zip writer: the same decoded values, and our file no
// more than a few percent larger (libdeflate at the same level as OpenEXR's zlib).
TEST(ExrOwnEncoder, MatchesOpenExrsZipWriterInPixelsAndSize) {
  TempDir dir("exr-zip");
  const Frame f(160, 90);
  const std::string ours = dir / "ours.exr", theirs = dir / "theirs.exr";
  writeExrChannels(ours, f.w, f.h, f.channels(), {});

  Imf::Header header(f.w, f.h);
  header.compression() = Imf::ZIP_COMPRESSION;
  std::vector<std::vector<float>> floats;
  std::vector<std::vector<Imath::half>> halves;
  Imf::FrameBuffer fb;  // OpenEXR writes each channel from memory of its own type
  for (const std::string& n : kNames) {
    const bool isFloat = n == "depth.Z" || n == "normal.X";
    header.channels().insert(n, Imf::Channel(isFloat ? Imf::FLOAT : Imf::HALF));
    auto& p = floats.emplace_back(size_t(f.w) * f.h);
    for (int y = 0; y < f.h; ++y)
      for (int x = 0; x < f.w; ++x) p[size_t(y) * f.w + x] = f.expected(n, x, y);
    if (isFloat) {
      fb.insert(n, Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(p.data()), sizeof(float), sizeof(float) * f.w));
    } else {
      auto& q = halves.emplace_back(p.begin(), p.end());
      fb.insert(n, Imf::Slice(Imf::HALF, reinterpret_cast<char*>(q.data()), 2, 2 * size_t(f.w)));
    }
  }
  {
    Imf::OutputFile out(theirs.c_str(), header);
    out.setFrameBuffer(fb);
    out.writePixels(f.h);
  }
  int w = 0, h = 0;
  const auto a = readWithOpenExr(ours, w, h), b = readWithOpenExr(theirs, w, h);
  for (const std::string& n : kNames) EXPECT_EQ(a.at(n), b.at(n)) << n;
  const double sa = double(std::filesystem::file_size(ours)), sb = double(std::filesystem::file_size(theirs));
  EXPECT_LT(sa, 1.05 * sb) << "ours " << sa << " bytes, OpenEXR's " << sb;
  EXPECT_LT(sa, 0.9 * double(f.w) * f.h * (4 * 2 + 2 * 4)) << "the blocks were not compressed";
}

// Noise does not deflate: such blocks are stored as their data, and the reader takes them so.
TEST(ExrOwnEncoder, IncompressibleBlocksAreStoredAsTheirData) {
  TempDir dir("exr-zip");
  const int w = 64, h = 20;
  std::vector<float> noise(size_t(w) * h);
  std::mt19937 rng(3);
  for (float& v : noise) {
    uint32_t bits = rng() & 0x3fffffffu;  // finite, positive, every mantissa bit random
    std::memcpy(&v, &bits, 4);
  }
  const std::string path = dir / "noise.exr";
  writeExrChannels(path, w, h, {{"Y", ExrPixel::Float, ExrPixel::Float, noise.data(), 4, 4 * w}}, {});
  std::vector<unsigned char> data(size_t(w) * 16 * 4), scratch, out;
  std::memcpy(data.data(), noise.data(), data.size());
  EXPECT_EQ(zipExrBlock(data, 4, scratch, out), 0u) << "noise deflated";
  int rw = 0, rh = 0;
  const auto px = readWithOpenExr(path, rw, rh);
  EXPECT_EQ(px.at("Y"), noise);
}

TEST(ExrOwnEncoder, BadChannelsAreRefusedNamingTheFile) {
  TempDir dir("exr-zip");
  const float v = 1.0f;
  const std::string path = dir / "bad.exr";
  const ExrChannel y{"Y", ExrPixel::Float, ExrPixel::Float, &v, 0, 0};
  EXPECT_NE(testing::thrown([&] { writeExrChannels(path, 2, 2, {y, y}, {}); }).find("'Y' is given twice"),
            std::string::npos);
  EXPECT_NE(testing::thrown([&] { writeExrChannels(path, 2, 2, {}, {}); }).find(path), std::string::npos);
  ExrWriteOptions o;
  o.compression = "zip:x";
  EXPECT_NE(testing::thrown([&] { writeExrChannels(path, 2, 2, {y}, o); }).find("is not a number"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(path));
}

// exrCompressionAltersChannel is what the turntable's checks rely on to keep data layers exact
// (app/export/turntable_settings.cpp): every compression writes noisy half and float channels of
// the layout's names (and the suffixes DWA's rules name), OpenEXR reads them back, and a channel
// changed exactly when the function says the compression alters it.
TEST(ExrCompressionRules, AlteredChannelsAreTheOnesOpenExrChanges) {
  TempDir dir("exr-rules");
  const int w = 64, h = 32;
  const char* names[] = {"R", "G", "B", "A", "Z", "normal.X", "normal.Y", "normal.Z", "depth.Z", "material.R",
                         "ao.Y", "CryptoMaterial00.R", "CryptoMaterial00.A", "c.BY", "c.RY", "c.r", "c.id"};
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-2.0f, 2.0f);
  std::vector<std::vector<float>> floats;
  std::vector<std::vector<uint16_t>> halves;
  for (size_t k = 0; k < std::size(names); ++k) {
    floats.emplace_back(size_t(w) * h);
    halves.emplace_back(size_t(w) * h);
    for (size_t i = 0; i < floats.back().size(); ++i) {
      floats.back()[i] = u(rng);  // a full 24-bit mantissa: what pxr24 rounds
      halves.back()[i] = Imath::half(u(rng)).bits();
    }
  }
  for (const char* compression : {"none", "rle", "zip", "zips", "piz", "pxr24", "b44", "b44a", "dwaa", "dwab"})
    for (ExrPixel type : {ExrPixel::Half, ExrPixel::Float}) {
      const bool isFloat = type == ExrPixel::Float;
      std::vector<ExrChannel> channels;
      for (size_t k = 0; k < std::size(names); ++k)
        channels.push_back({names[k], type, type,
                            isFloat ? static_cast<const void*>(floats[k].data()) : halves[k].data(),
                            isFloat ? 4 : 2, std::ptrdiff_t(isFloat ? 4 : 2) * w});
      const std::string path = dir / (std::string("rules_") + compression + (isFloat ? "_float" : "_half") + ".exr");
      ExrWriteOptions o;
      o.compression = compression;
      writeExrChannels(path, w, h, channels, o);
      Imf::InputFile file(path.c_str());
      for (size_t k = 0; k < std::size(names); ++k) {
        std::vector<float> back(size_t(w) * h);
        Imf::FrameBuffer fb;
        fb.insert(names[k], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(back.data()), 4, 4 * size_t(w)));
        file.setFrameBuffer(fb);
        file.readPixels(0, h - 1);
        bool changed = false;
        for (size_t i = 0; i < back.size(); ++i) {
          Imath::half hv;
          hv.setBits(halves[k][i]);
          changed |= back[i] != (isFloat ? floats[k][i] : float(hv));
        }
        EXPECT_EQ(changed, exrCompressionAltersChannel(compression, names[k], type))
            << compression << " " << (isFloat ? "float " : "half ") << names[k];
      }
    }
  // Small integers (material ids): pxr24's 24-bit floats keep them, DWA does not.
  std::vector<float> ids(size_t(w) * h);
  for (size_t i = 0; i < ids.size(); ++i) ids[i] = float((i * 7919) % 65536);
  for (const char* compression : {"pxr24", "dwaa"}) {
    const std::string path = dir / (std::string("ids_") + compression + ".exr");
    ExrWriteOptions o;
    o.compression = compression;
    writeExrChannels(path, w, h, {{"material.R", ExrPixel::Float, ExrPixel::Float, ids.data(), 4, 4 * w}}, o);
    Imf::InputFile file(path.c_str());
    std::vector<float> back(ids.size());
    Imf::FrameBuffer fb;
    fb.insert("material.R", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(back.data()), 4, 4 * size_t(w)));
    file.setFrameBuffer(fb);
    file.readPixels(0, h - 1);
    EXPECT_EQ(back != ids, exrCompressionAltersChannel(compression, "material.R", ExrPixel::Float, true)) << compression;
  }
  EXPECT_TRUE(exrCompressionAltersChannel("dwaa:45", "material.R", ExrPixel::Float)) << "a level suffix";
  EXPECT_FALSE(exrCompressionAltersChannel("zip:9", "material.R", ExrPixel::Float));
}

}  // namespace
}  // namespace eyetooth
