// Input files are bounded (#15 items 2, 3): only regular files are read, bytes are capped while
// reading, a header's claimed dimensions × channels are checked before pixels are allocated,
// and every error names the file. Environment maps reach only the reader their extension names.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "render/core/atomic_file.h"
#include "tests/test_files.h"
#include "render/core/environment.h"
#include "render/core/image.h"
#include "render/core/image_read.h"
#include "render/core/preset.h"

namespace fs = std::filesystem;
using namespace eyetooth;
using eyetooth::testing::thrown;

namespace {
// This file's temporary folders (tests/test_files.h).
struct TempDir : eyetooth::testing::TempDir {
  TempDir() : eyetooth::testing::TempDir("bounded") {}
};
}  // namespace

namespace {

// A 1x1 zip EXR with `channels` half channels (A, B, G, then M01.., then R: OpenEXR sorts
// names, so R..A span them all) whose header then claims w x h: data and display window
// patched, and the line offset table padded to the claimed 16-line blocks so that OpenEXR
// opens it. The file is a few kilobytes.
void writeLyingExr(const std::string& path, int channels, int w, int h) {
  auto out = OIIO::ImageOutput::create("openexr");
  OIIO::ImageSpec spec(1, 1, channels, OIIO::TypeDesc::HALF);
  spec.attribute("compression", "zip");
  spec.channelnames = {"R", "G", "B", "A"};
  for (int c = 4; c < channels; ++c) spec.channelnames.push_back((c < 10 ? "M0" : "M") + std::to_string(c));
  spec.alpha_channel = 3;
  std::vector<float> px(size_t(channels), 0.5f);
  ASSERT_TRUE(out->open(path, spec) && out->write_image(OIIO::TypeDesc::FLOAT, px.data()) && out->close());
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  for (const char* name : {"dataWindow", "displayWindow"}) {
    const std::string key = std::string(name) + '\0' + "box2i" + '\0';
    const size_t at = bytes.find(key);
    ASSERT_NE(at, std::string::npos) << name;
    const int32_t box[4] = {0, 0, w - 1, h - 1};
    std::memcpy(&bytes[at + key.size() + 4], box, sizeof box);  // after the attribute's size
  }
  size_t i = 8;  // magic + version; then name\0 type\0 int32 size, value ... until an empty name
  while (bytes[i] != 0) {
    const size_t nameEnd = bytes.find('\0', i), typeEnd = bytes.find('\0', nameEnd + 1);
    int32_t n = 0;
    std::memcpy(&n, &bytes[typeEnd + 1], 4);
    i = typeEnd + 5 + size_t(n);
  }
  bytes.insert(i + 1 + 8, size_t((h + 15) / 16 - 1) * 8, '\0');  // the missing offsets, as 0
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

}  // namespace

TEST(BoundedInput, ReadFileRefusesDevicesAndFifosNamingThem) {
  TempDir t;
  EXPECT_NE(thrown([] { readFile("/dev/zero", 4u << 20); }).find("'/dev/zero' is not a regular file"), std::string::npos);
  const std::string fifo = t / "preset.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // Opened without waiting for a writer (O_NONBLOCK), then refused: the test would hang otherwise.
  EXPECT_NE(thrown([&] { readFile(fifo); }).find("'" + fifo + "' is not a regular file"), std::string::npos);
  Look look;
  EXPECT_NE(thrown([&] { loadPresetFile(fifo, look); }).find(fifo), std::string::npos);
  EXPECT_NE(thrown([&] { loadPresetFile("/dev/zero", look); }).find("/dev/zero"), std::string::npos);
  EXPECT_NE(thrown([&] { readFile(t.dir.string()); }).find("is a directory"), std::string::npos);
  EXPECT_NE(thrown([&] { readFile(t / "none.json"); }).find("no such file"), std::string::npos);
}

TEST(BoundedInput, ReadFileCapsTheBytesRead) {
  TempDir t;
  const std::string p = t / "big.json";
  std::ofstream(p) << std::string(5000, ' ');
  EXPECT_EQ(readFile(p, 5000).size(), 5000u);
  const std::string e = thrown([&] { readFile(p, 4999); });
  EXPECT_NE(e.find("'" + p + "': file is 5000 bytes, over the limit of 4999"), std::string::npos) << e;
  std::ofstream(t / "empty.json");
  EXPECT_EQ(readFile(t / "empty.json"), "");
}

TEST(BoundedInput, ExrClaimingHugeChannelsIsRefusedBeforeAllocating) {
  TempDir t;
  const std::string p = t / "claims.exr";
  writeLyingExr(p, 16, 8192, 4096);
  ASSERT_LT(fs::file_size(p), 8192u);
  std::unique_ptr<imageio::Input> in;
  ASSERT_EQ(imageio::open("openexr", p, nullptr, 0, in), "");
  ASSERT_EQ(in->header().channels.size(), 16u);
  // Only the R, G, B, A span is ever allocated (it was all 16 channels: 2 GiB), and what the
  // header claims is checked against the limit before the buffer exists.
  EXPECT_EQ(imageio::readBytes(in->header()), size_t(8192) * 4096 * 4 * sizeof(float));
  Image img;
  const std::string e = imageio::readRgba(*in, size_t(64) << 20, false, img);
  EXPECT_EQ(e, "image claims 8192x4096 x 4 channels (512 MiB as float), over the limit of 64 MiB");
  EXPECT_TRUE(img.pixels.empty());
  // One named channel (compare's material layer): its claim is checked the same way.
  const int m05 = imageio::findChannel(in->header(), "M05");
  ASSERT_GE(m05, 0);
  EXPECT_EQ(imageio::findChannel(in->header(), "material.R"), -1);
  EXPECT_EQ(imageio::readChannel(*in, m05, size_t(64) << 20, img),
            "image claims 8192x4096 (128 MiB as float), over the limit of 64 MiB");
  EXPECT_TRUE(img.pixels.empty());
  // Through readImage with a smaller size limit: refused from the header, naming the file.
  const std::string e2 = thrown([&] { readImage(p, 4096); });
  EXPECT_NE(e2.find("'" + p + "': image is 8192x4096, larger than the limit 4096x4096"), std::string::npos) << e2;
  // A claim that fits is read and fails as truncated, naming the file (never std::bad_alloc).
  const std::string p4 = t / "claims4.exr";
  writeLyingExr(p4, 16, 1024, 512);
  const std::string e4 = thrown([&] { loadEnvironmentMap(p4); });
  EXPECT_NE(e4.find("'" + p4 + "': truncated or corrupt image"), std::string::npos) << e4;
}

TEST(BoundedInput, EnvironmentMapsUseTheReaderTheirExtensionNames) {
  TempDir t;
  // A TIFF named .exr: OIIO's fallback would parse it as TIFF; the EXR reader refuses it.
  const std::string tif = t / "real.tif", exr = t / "fake.exr";
  {
    auto out = OIIO::ImageOutput::create("tiff");
    OIIO::ImageSpec spec(8, 4, 3, OIIO::TypeDesc::FLOAT);
    std::vector<float> px(8 * 4 * 3, 1.0f);
    ASSERT_TRUE(out->open(tif, spec) && out->write_image(OIIO::TypeDesc::FLOAT, px.data()) && out->close());
  }
  fs::rename(tif, exr);
  const std::string e = thrown([&] { loadEnvironmentMap(exr); });
  EXPECT_NE(e.find("'" + exr + "'"), std::string::npos) << e;
  EXPECT_NE(e.find("not a valid openexr file"), std::string::npos) << e;
  // z.exr -> /dev/zero hung in OIIO's IFF reader; a FIFO would block. Both refused at once.
  const std::string z = t / "z.exr", fifo = t / "f.hdr";
  fs::create_symlink("/dev/zero", z);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(thrown([&] { loadEnvironmentMap(z); }).find("'" + z + "': is not a regular file"), std::string::npos);
  EXPECT_NE(thrown([&] { loadEnvironmentMap(fifo); }).find("'" + fifo + "': is not a regular file"), std::string::npos);
  EXPECT_NE(thrown([&] { readImage(z); }).find("not a regular file"), std::string::npos);
}

TEST(BoundedInput, EnvironmentPathsAreAcceptedAlikeEverywhere) {
  // A PNG dropped on the editor used to pass preset validation and then fail in `render`.
  // Validation (preset and --set) and the loader now agree on every name.
  for (const char* name : {"sky.png", "sky.jpg", "sky.tif", "sky.exr", "sky.HDR", "sky"}) {
    const std::string path = std::string("/nonexistent/") + name;
    Look look;
    const bool presetOk = parsePreset(std::string("{\"env\": {\"path\": \"") + path + "\"}}", look).empty();
    const bool setOk = applyOverride("env.path=" + path, look).empty();
    const std::string loadError = thrown([&] { loadEnvironmentMap(path); });
    const bool loaderTakesName = loadError.find("must be .exr or .hdr") == std::string::npos;
    EXPECT_EQ(presetOk, loaderTakesName) << name << ": " << loadError;
    EXPECT_EQ(setOk, loaderTakesName) << name;
    const bool envExt = fs::path(name).extension() == ".exr" || fs::path(name).extension() == ".HDR";
    EXPECT_EQ(presetOk, envExt) << name;
  }
  Look look;
  const auto problems = parsePreset("{\"env\": {\"path\": \"photo.png\"}}", look);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].str("p.json"), "p.json: env.path: environment maps must be .exr or .hdr");
}
