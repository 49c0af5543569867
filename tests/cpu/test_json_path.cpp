// Paths in JSON files round-trip whatever their bytes (render/core/json_path.h, issue #15 item 8).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "render/core/json_path.h"
#include "render/core/params.h"
#include "render/core/preset.h"

namespace eyetooth {
namespace {

TEST(JsonPath, Utf8Validation) {
  EXPECT_TRUE(isValidUtf8(""));
  EXPECT_TRUE(isValidUtf8("plain/path.exr"));
  EXPECT_TRUE(isValidUtf8("r\xC3\xA9nder/\xE2\x82\xAC/\xF0\x9F\x98\x80"));  // é, €, an emoji
  EXPECT_FALSE(isValidUtf8("r\xE9nder"));                                   // Latin-1 é
  EXPECT_FALSE(isValidUtf8("\xC0\xAF"));                                    // overlong '/'
  EXPECT_FALSE(isValidUtf8("\xED\xA0\x80"));                                // a surrogate
  EXPECT_FALSE(isValidUtf8("\xF4\x90\x80\x80"));                            // above U+10FFFF
  EXPECT_FALSE(isValidUtf8("\xE2\x82"));                                    // cut short
  EXPECT_EQ(utf8Lossy("a\xE9z"), "a\xEF\xBF\xBDz");
}

TEST(JsonPath, EveryByteStringRoundTripsThroughJsonText) {
  std::vector<std::string> paths = {"", "out/f_0001.exr", "r\xC3\xA9nder", "r\xE9nder/f.png", std::string("a\0b", 3)};
  std::string all;
  for (int c = 1; c < 256; ++c) all += char(c);
  paths.push_back(all);
  for (const std::string& p : paths) {
    const nlohmann::ordered_json j = jsonFromPath<nlohmann::ordered_json>(p);
    const std::string text = j.dump();  // throws on invalid UTF-8: must not
    std::string back;
    ASSERT_TRUE(pathFromJson(nlohmann::ordered_json::parse(text), back)) << text;
    EXPECT_EQ(back, p);
    EXPECT_EQ(j.is_string(), isValidUtf8(p));
  }
  std::string out;
  EXPECT_FALSE(pathFromJson(nlohmann::json(3), out));
  EXPECT_FALSE(pathFromJson(nlohmann::json{{"bytes", "abc"}}, out)) << "odd length";
  EXPECT_FALSE(pathFromJson(nlohmann::json{{"bytes", "zz"}}, out)) << "not hex";
}

TEST(JsonPath, PresetsKeepPathsThatAreNotUtf8) {
  Look look;
  look[P::env_path].path = "/maps/r\xE9nder/studio.hdr";
  look.parts["eyeL"].textures["albedo"] = "tex/\xFF.png";
  const std::string text = serializePreset(look);  // would throw in nlohmann without the bytes form
  Look back;
  const auto problems = parsePreset(text, back);
  ASSERT_TRUE(problems.empty()) << problems.front().str("preset");
  EXPECT_EQ(back[P::env_path].path, look[P::env_path].path);
  EXPECT_EQ(back.parts["eyeL"].textures["albedo"], "tex/\xFF.png");
  EXPECT_NE(text.find("\"bytes\""), std::string::npos);
  Look plain;
  EXPECT_EQ(serializePreset(plain).find("\"bytes\""), std::string::npos) << "UTF-8 paths stay plain strings";
}

}  // namespace
}  // namespace eyetooth
