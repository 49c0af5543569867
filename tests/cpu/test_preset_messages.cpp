// Numbers and messages (#15 items 6, 7): no undefined int/float casts, the user's value in
// every message, no hex, duplicate keys refused naming both lines, keys escaped, every
// problem listed, and "did you mean" only for names that are close.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "render/core/preset.h"

namespace fs = std::filesystem;
using namespace eyetooth;

namespace {

// Every problem of parsing `text`, one "path: message" a line.
std::string problemsOf(const std::string& text) {
  Look look;
  std::string out;
  for (const auto& p : parsePreset(text, look)) out += p.path + ": " + p.message + "\n";
  return out;
}

}  // namespace

TEST(PresetNumbers, OutOfRangeValuesShowWhatTheUserWrote) {
  // int(x) on these was undefined behaviour and printed -2147483648.
  EXPECT_EQ(problemsOf(R"({"eye": {"texture_size": 2147483648}})"),
            "eye.texture_size: value 2147483648 is out of range [256, 4096]\n");
  EXPECT_EQ(problemsOf(R"({"eye": {"texture_size": 1e20}})"), "eye.texture_size: value 1e+20 is out of range [256, 4096]\n");
  EXPECT_EQ(problemsOf(R"({"eye": {"texture_size": 512.5}})"), "eye.texture_size: expected an integer, got 512.5\n");
  // 1e39 is a finite number, just not a float: out of range, not "not finite".
  EXPECT_EQ(problemsOf(R"({"camera": {"fov": 1e39}})").find("camera.fov: value 1e+39 is out of range ["), 0u);
  // 2^64 - 1 arrived as unsigned and wrapped to -1 ("expected >= 1").
  EXPECT_EQ(problemsOf(R"({"version": 18446744073709551615})"),
            "version: preset version 18446744073709551615 is newer than this eyetooth supports (1): upgrade eyetooth\n");
}

TEST(PresetNumbers, SetRefusesHexInfAndShowsTheTypedValue) {
  Look look;
  EXPECT_EQ(applyOverride("eye.texture_size=0x10", look), "--set eye.texture_size: expected an integer, got '0x10'");
  EXPECT_EQ(applyOverride("post.exposure=0x10", look), "--set post.exposure: expected a number, got '0x10'");
  EXPECT_EQ(applyOverride("post.exposure=inf", look), "--set post.exposure: expected a number, got 'inf'");
  EXPECT_EQ(applyOverride("post.exposure=nan", look), "--set post.exposure: expected a number, got 'nan'");
  EXPECT_EQ(applyOverride("eye.texture_size=2147483648", look),
            "--set eye.texture_size: value 2147483648 is out of range [256, 4096]");
  EXPECT_EQ(applyOverride("eye.texture_size=1e20", look), "--set eye.texture_size: value 1e20 is out of range [256, 4096]");
  EXPECT_EQ(applyOverride("camera.fov=1e39", look).find("--set camera.fov: value 1e39 is out of range"), 0u);
  EXPECT_EQ(applyOverride("light0.color=1,2,1e999", look).find("--set light0.color: component 2: value 1e999 is out of range"), 0u);
  EXPECT_EQ(applyOverride("eye.texture_size=512", look), "");
  EXPECT_EQ(look.i(P::eye_texture_size), 512);
  EXPECT_EQ(applyOverride("post.exposure=+1.5e-1", look), "");
  EXPECT_FLOAT_EQ(look.f(P::post_exposure), 0.15f);
}

TEST(PresetMessages, DuplicateKeysAreRefusedNamingBothLines) {
  const std::string text = "{\n  \"camera\": {\n    \"fov\": 30,\n    \"fov\": 40\n  },\n  \"camera\": {}\n}\n";
  EXPECT_EQ(problemsOf(text),
            "camera.fov: duplicate key: given on line 3 and again on line 4 (a preset names each key once)\n"
            "camera: duplicate key: given on line 2 and again on line 6 (a preset names each key once)\n");
  // Decoded before comparing: "\u0066ov" is "fov".
  EXPECT_NE(problemsOf(R"({"camera": {"fov": 30, "\u0066ov": 40}})").find("camera.fov: duplicate key"), std::string::npos);
  EXPECT_EQ(problemsOf(R"({"camera": {"fov": 30}, "post": {"fov": 1}})").find("duplicate"), std::string::npos);
}

TEST(PresetMessages, KeysAreEscapedAndEveryProblemIsListed) {
  // A NUL or newline in a key cut the report short; now each problem is one line.
  const std::string text = "{\"camera\": {\"a\\u0000b\": 1, \"x\\ny\": 2, \"\": 3}, \"blendshapes\": {\"\": 1}, \"post\": {\"exposure\": \"x\"}}";
  const std::string p = problemsOf(text);
  EXPECT_NE(p.find("camera.\"a\\u0000b\": unknown key\n"), std::string::npos) << p;
  EXPECT_NE(p.find("camera.\"x\\ny\": unknown key\n"), std::string::npos) << p;
  EXPECT_NE(p.find("camera.\"\": empty key\n"), std::string::npos) << p;
  EXPECT_NE(p.find("blendshapes.\"\": empty blendshape name\n"), std::string::npos) << p;
  EXPECT_NE(p.find("post.exposure: expected a number, got a string\n"), std::string::npos) << p;
  EXPECT_EQ(std::count(p.begin(), p.end(), '\n'), 5) << p;
  EXPECT_EQ(p.find('\0'), std::string::npos);
}

TEST(PresetMessages, FileErrorsNameTheFileAndRootPath) {
  const fs::path f = fs::temp_directory_path() / ("eyetooth-big-" + std::to_string(::getpid()) + ".json");
  std::ofstream(f) << std::string((4u << 20) + 1, ' ');
  Look look;
  try {
    loadPresetFile(f.string(), look);
    ADD_FAILURE() << "an oversize preset was read";
  } catch (const std::exception& e) {
    EXPECT_EQ(std::string(e.what()), f.string() + ": <root>: file is 4194305 bytes, over the limit of 4194304");
  }
  fs::remove(f);
}

TEST(PresetMessages, DidYouMeanOnlyForCloseNames) {
  // Every short unknown key used to get "did you mean 'ao'".
  for (const char* typed : {"xyz", "zz", "foo", "abcd"}) {
    const std::string p = problemsOf(std::string("{\"") + typed + "\": {}}");
    EXPECT_EQ(p.find("did you mean"), std::string::npos) << typed << ": " << p;
  }
  EXPECT_NE(problemsOf(R"({"camra": {}})").find("did you mean 'camera'"), std::string::npos);
  EXPECT_NE(problemsOf(R"({"post": {"exposur": 1}})").find("did you mean 'post.exposure'"), std::string::npos);
  EXPECT_EQ(suggestParam("camera.fvo"), "camera.fov");
  EXPECT_EQ(suggestParam("q"), "");
}

// Found by tests/fuzz/fuzz_set: "did you mean" ran the full edit distance between every
// unknown key and every parameter, so a 1 MB key took 11 s (a 4 MiB preset of long keys,
// 41 s) in the release build. Lengths that rule a name out now skip the distance. The bound
// is ten times what the ASan build needs (0.3 s) and a quarter of what the release build took.
TEST(PresetMessages, AHugeUnknownKeyIsReportedAtOnce) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string key(1 << 20, 'x');
  const std::string p = problemsOf("{\"camera\": {\"" + key + "\": 1}, \"" + key + "\": {}}");
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(p, "camera." + key + ": unknown key\n" + key + ": unknown key\n");
  EXPECT_LT(s, 3.0);
  EXPECT_EQ(suggestParam("camera.fvo" + std::string(1, 'v')), "camera.fov");  // lengths close: still judged
}
