// Cryptomatte (render/core/cryptomatte.h, issue #15 item 11): the hash, the float ids, the
// ranks and coverage, and the layers and header a compositor reads.
#include <gtest/gtest.h>

#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfStringAttribute.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/export/frame_encoder.h"
#include "render/core/cryptomatte.h"
#include "render/core/shading_models.h"

namespace fs = std::filesystem;

namespace eyetooth {
namespace {

TEST(Cryptomatte, MurmurHash3MatchesThePublishedVectors) {
  EXPECT_EQ(murmurHash3_32("", 0), 0u);
  EXPECT_EQ(murmurHash3_32("", 1), 0x514E28B7u);
  EXPECT_EQ(murmurHash3_32("hello", 0), 0x248BFA47u);
  EXPECT_EQ(murmurHash3_32("Hello, world!", 1234), 0xFAF6CDB3u);
  EXPECT_EQ(murmurHash3_32("The quick brown fox jumps over the lazy dog", 0), 0x2E4FF723u);
}

TEST(Cryptomatte, IdsAreNormalFloatsWithTheHashsMantissa) {
  for (const ShadingModelInfo& m : shadingModels()) {
    const float id = cryptomatteId(m.name);
    EXPECT_TRUE(std::isnormal(id)) << m.name << ": never zero, denormal, inf or NaN";
    uint32_t bits;
    std::memcpy(&bits, &id, 4);
    EXPECT_EQ(bits & 0x807FFFFFu, murmurHash3_32(m.name) & 0x807FFFFFu) << "sign and mantissa kept";
    EXPECT_EQ(cryptomatteHex(m.name).size(), 8u);
  }
}

TEST(Cryptomatte, RanksAreTheMostCoveringIdsWithTheirCoverage) {
  // One output pixel from 2x2 samples: three skin, one sclera; a second pixel all background.
  Image ids(4, 2, 4);
  auto put = [&](int x, int y, int id) {
    ids.at(x, y)[0] = float(id);
    ids.at(x, y)[3] = id ? 1.0f : 0.0f;
  };
  put(0, 0, 4), put(1, 0, 4), put(0, 1, 4), put(1, 1, 2);
  auto name = [](int id) { return id == 4 ? std::string("skin") : id == 2 ? std::string("sclera") : std::string(); };
  const Image r = cryptomatteRanks(ids, 2, 4, 3, name);
  ASSERT_EQ(r.width, 2);
  ASSERT_EQ(r.channels, 8);
  EXPECT_EQ(r.at(0, 0)[0], cryptomatteId("skin"));
  EXPECT_FLOAT_EQ(r.at(0, 0)[1], 0.75f);
  EXPECT_EQ(r.at(0, 0)[2], cryptomatteId("sclera"));
  EXPECT_FLOAT_EQ(r.at(0, 0)[3], 0.25f);
  for (int c = 4; c < 8; ++c) EXPECT_EQ(r.at(0, 0)[c], 0.0f) << "no third id";
  for (int c = 0; c < 8; ++c) EXPECT_EQ(r.at(1, 0)[c], 0.0f) << "background: no id";
}

TEST(Cryptomatte, FrameExrHasTheLayersAndAManifestACompositorReads) {
  Image beauty(2, 1, 4), ids(4, 2, 4);
  for (float& v : beauty.pixels) v = 1.0f;
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) {
      ids.at(x, y)[0] = float(x < 3 ? ET_MATERIAL_IRIS : ET_MATERIAL_CORNEA);
      ids.at(x, y)[3] = 1.0f;
    }
  FrameExrOptions o;
  o.cryptomatte = true;
  o.cryptoSamples = &ids;
  o.cryptoSupersample = 2;
  const fs::path dir = fs::path(EYETOOTH_TEST_OUTPUT_DIR) / "cryptomatte";
  fs::create_directories(dir);
  const std::string path = (dir / "crypto.exr").string();
  writeFrameExr(path, beauty, {}, Look(), o);

  Imf::InputFile file(path.c_str());
  std::string manifest, hash, conversion;
  for (auto it = file.header().begin(); it != file.header().end(); ++it) {
    const std::string n = it.name();
    if (n.rfind("cryptomatte/", 0) != 0) continue;
    const auto* a = dynamic_cast<const Imf::StringAttribute*>(&it.attribute());
    ASSERT_NE(a, nullptr) << n;
    if (n.size() > 9 && n.substr(n.size() - 9) == "/manifest") manifest = a->value();
    if (n.size() > 5 && n.substr(n.size() - 5) == "/hash") hash = a->value();
    if (n.size() > 11 && n.substr(n.size() - 11) == "/conversion") conversion = a->value();
  }
  EXPECT_EQ(hash, "MurmurHash3_32");
  EXPECT_EQ(conversion, "uint32_to_float32");
  const auto m = nlohmann::json::parse(manifest);
  ASSERT_TRUE(m.contains("iris"));
  EXPECT_EQ(m["iris"], cryptomatteHex("iris"));

  // The matte of "iris" as a keyer computes it: the coverage of the ranks whose id matches.
  float px[2][4] = {};
  Imf::FrameBuffer fb;
  const char* ch[] = {"CryptoMaterial00.R", "CryptoMaterial00.G", "CryptoMaterial00.B", "CryptoMaterial00.A"};
  std::vector<float> planes[4];
  for (int c = 0; c < 4; ++c) {
    planes[c].assign(2, 0.0f);
    fb.insert(ch[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(planes[c].data()), sizeof(float), sizeof(float) * 2));
  }
  file.setFrameBuffer(fb);
  file.readPixels(0, 0);
  for (int x = 0; x < 2; ++x)
    for (int c = 0; c < 4; ++c) px[x][c] = planes[c][size_t(x)];
  auto matte = [&](int x, const char* name) {
    const float id = cryptomatteId(name);
    return (px[x][0] == id ? px[x][1] : 0.0f) + (px[x][2] == id ? px[x][3] : 0.0f);
  };
  EXPECT_FLOAT_EQ(matte(0, "iris"), 1.0f);
  EXPECT_FLOAT_EQ(matte(1, "iris"), 0.5f) << "an edge pixel: two of four samples";
  EXPECT_FLOAT_EQ(matte(1, "cornea"), 0.5f);
  EXPECT_FLOAT_EQ(matte(0, "skin"), 0.0f);
}

}  // namespace
}  // namespace eyetooth
