// Presets: round trips, partial presets, and a corpus of malformed input that
// must each be reported (with JSON path) and leave the look untouched.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "render/core/atomic_file.h"
#include "render/core/preset.h"

using namespace eyetooth;
namespace fs = std::filesystem;

TEST(Preset, EmptyObjectIsAllDefaults) {
  Look l;
  l.setF(P::camera_fov, 60);
  EXPECT_TRUE(parsePreset("{}", l).empty());
  EXPECT_EQ(l, Look());
}

TEST(Preset, SaveLoadSaveIsByteIdentical) {
  Look l;
  l.setF(P::camera_fov, 33.3f);
  l.setV3(P::surface_diffuse_albedo, {0.1f, 0.2f, 0.3f});
  l.setI(P::post_tonemap, 0);
  l.setF(P::post_exposure, -1.0f / 3.0f);
  const std::string a = serializePreset(l);
  Look back;
  ASSERT_TRUE(parsePreset(a, back).empty());
  EXPECT_EQ(back, l);
  EXPECT_EQ(serializePreset(back), a);
  EXPECT_NE(a.find("\"fov\": 33.3"), std::string::npos) << "floats are written in shortest form:\n" << a;
}

// "description" says what a look is for: kept through save and load, and a string or an error.
TEST(Preset, DescriptionRoundTripsAndMustBeAString) {
  Look l;
  l.description = "Outdoor daylight: the built-in sky with a sharp sun.";
  const std::string text = serializePreset(l);
  Look back;
  ASSERT_TRUE(parsePreset(text, back).empty());
  EXPECT_EQ(back.description, l.description);
  EXPECT_EQ(serializePreset(back), text);
  EXPECT_EQ(serializePreset(Look()).find("description"), std::string::npos) << "no empty description is written";
  Look bad;
  const auto problems = parsePreset(R"({"description": 3})", bad);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].path, "description");
  EXPECT_EQ(problems[0].message, "expected a string, got a number");
}

TEST(Preset, PartialPresetKeepsOtherDefaults) {
  Look l;
  ASSERT_TRUE(parsePreset(R"({"format":"eyetooth-preset","version":1,"post":{"exposure":1.5}})", l).empty());
  EXPECT_FLOAT_EQ(l.f(P::post_exposure), 1.5f);
  EXPECT_TRUE(l.isDefault(P::camera_fov));
}

struct BadCase {
  const char* name;
  std::string text;
  const char* path;     // expected JSON path of the first problem
  const char* message;  // expected substring of its message
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

class MalformedPreset : public ::testing::TestWithParam<BadCase> {};

TEST_P(MalformedPreset, IsReportedAndLeavesTheLookUntouched) {
  const BadCase& c = GetParam();
  Look live;
  live.setF(P::camera_fov, 42.0f);
  const Look before = live;
  const auto problems = parsePreset(c.text, live);
  ASSERT_FALSE(problems.empty()) << c.name;
  EXPECT_EQ(problems[0].path, c.path) << problems[0].message;
  EXPECT_NE(problems[0].message.find(c.message), std::string::npos) << problems[0].message;
  EXPECT_EQ(live, before);
}

INSTANTIATE_TEST_SUITE_P(
    Corpus, MalformedPreset,
    ::testing::Values(
        BadCase{"truncated", R"({"camera": {"fov": 3)", "<root>", "invalid JSON"},
        BadCase{"not_object", "[1,2,3]", "<root>", "expected a JSON object"},
        BadCase{"wrong_type", R"({"camera": {"fov": "wide"}})", "camera.fov", "expected a number"},
        BadCase{"wrong_group_type", R"({"camera": 3})", "camera", "expected an object"},
        BadCase{"nan", R"({"camera": {"fov": NaN}})", "<root>", "invalid JSON"},
        BadCase{"infinity", R"({"camera": {"fov": Infinity}})", "<root>", "invalid JSON"},
        BadCase{"overflow", R"({"camera": {"fov": 1e999}})", "<root>", "overflow"},
        BadCase{"out_of_range", R"({"camera": {"fov": 1000}})", "camera.fov", "out of range"},
        BadCase{"unknown_key", R"({"camera": {"fvo": 30}})", "camera.fvo", "did you mean 'camera.fov'"},
        BadCase{"unknown_group", R"({"camra": {"fov": 30}})", "camra", "did you mean 'camera'"},
        BadCase{"bad_enum", R"({"post": {"tonemap": "aces"}})", "post.tonemap", "not one of"},
        BadCase{"bad_vec3", R"({"camera": {"position": [1, 2]}})", "camera.position", "3 numbers"},
        BadCase{"huge_array", R"({"camera": {"position": [)" + [] {
          std::string s;
          for (int i = 0; i < 100000; ++i) s += (i ? ",1" : "1");
          return s;
        }() + "]}}", "camera.position", "3 numbers"},
        BadCase{"deep_nesting", std::string(100000, '[') + std::string(100000, ']'), "<root>", "nested deeper"},
        BadCase{"newer_version", R"({"format":"eyetooth-preset","version":99})", "version", "newer"},
        BadCase{"wrong_format", R"({"format":"something-else","version":1})", "format", "eyetooth-preset"},
        BadCase{"bool_type", R"({"light0": {"enabled": 1}})", "light0.enabled", "true or false"}),
    [](const ::testing::TestParamInfo<BadCase>& i) { return std::string(i.param.name); });

TEST(Preset, EveryProblemIsReported) {
  Look l;
  auto p = parsePreset(R"({"camera": {"fov": "x", "position": 1}, "post": {"nope": 1}})", l);
  EXPECT_EQ(p.size(), 3u);
}

TEST(Preset, OverridesUseTheSameNames) {
  Look l;
  EXPECT_EQ(applyOverride("post.exposure=2", l), "");
  EXPECT_FLOAT_EQ(l.f(P::post_exposure), 2.0f);
  EXPECT_NE(applyOverride("post.exposur=2", l).find("did you mean 'post.exposure'"), std::string::npos);
  EXPECT_NE(applyOverride("post.exposure", l).find("name=value"), std::string::npos);
  EXPECT_NE(applyOverride("camera.fov=-3", l).find("out of range"), std::string::npos);
}

// Found by tests/fuzz/fuzz_set: --set took names a saved preset cannot hold (an empty part
// name in the textures form, names that are not UTF-8), so the preset it saved failed to
// load, and a refused part --set left an empty entry for the part behind.
TEST(Preset, PartOverridesTheSavedPresetCannotHoldAreRefused) {
  Look l;
  EXPECT_NE(applyOverride("parts..textures.albedo=x.png", l).find("empty part name"), std::string::npos);
  EXPECT_NE(applyOverride("parts.M_Face.model=skni", l).find("did you mean 'skin'"), std::string::npos);
  EXPECT_NE(applyOverride("parts.M_Face.colour=red", l).find("unknown part setting"), std::string::npos);
  // Names that are not UTF-8 came back from the saved preset with U+FFFD, two of them as one
  // duplicate key. File names keep their bytes (render/core/json_path.h).
  EXPECT_NE(applyOverride("parts.M_\xFF.visible=false", l).find("not valid UTF-8"), std::string::npos);
  EXPECT_NE(applyOverride("blendshapes.jaw\xFE=0.5", l).find("not valid UTF-8"), std::string::npos);
  EXPECT_TRUE(l.parts.empty());
  EXPECT_EQ(l.blendshapes, Look().blendshapes);
  ASSERT_EQ(applyOverride("parts.M_Face.textures.albedo=x\xFF.png", l), "");
  ASSERT_EQ(applyOverride("blendshapes.jaw\xC3\xA9=0.5", l), "");
  Look loaded;
  EXPECT_TRUE(parsePreset(serializePreset(l), loaded).empty());
  EXPECT_EQ(loaded, l);
}

TEST(Preset, AtomicSaveReplacesAndLeavesNoTemporaries) {
  const fs::path dir = fs::temp_directory_path() / ("eyetooth-preset-test-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "look.json").string();
  Look l;
  savePresetFile(path, l);
  l.setF(P::camera_fov, 50);
  savePresetFile(path, l);
  Look back;
  loadPresetFile(path, back);
  EXPECT_FLOAT_EQ(back.f(P::camera_fov), 50.0f);
  int files = 0;
  for (auto& e : fs::directory_iterator(dir)) { (void)e; ++files; }
  EXPECT_EQ(files, 1);
  EXPECT_THROW(savePresetFile((dir / "missing" / "x.json").string(), l), std::runtime_error);
  fs::remove_all(dir);
}

TEST(Preset, FileErrorsNameTheFile) {
  Look l;
  try {
    loadPresetFile("/nonexistent/p.json", l);
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/p.json"), std::string::npos);
  }
}

TEST(Preset, EveryShippedPresetValidates) {
  int count = 0;
  for (auto& e : fs::directory_iterator(EYETOOTH_SOURCE_DIR "/presets")) {
    if (e.path().extension() != ".json") continue;
    Look l;
    EXPECT_NO_THROW(loadPresetFile(e.path().string(), l)) << e.path();
    ++count;
  }
  EXPECT_GE(count, 1);
}

TEST(Preset, RelativePathsResolveAgainstThePresetsFolderWhereverItIsSaved) {
  Look look;
  look.baseDir = "/proj/looks";
  look[P::env_path].path = "../maps/studio.exr";
  look[P::scene_mesh].path = "/abs/head.obj";
  look.parts["skin"].textures["albedo"] = "tex/skin.png";
  const Look moved = rebaseLookPaths(look, "/proj/shots/sh010");
  EXPECT_EQ(moved.baseDir, "/proj/shots/sh010");
  EXPECT_EQ(moved[P::env_path].path, "../../maps/studio.exr");
  EXPECT_EQ(moved[P::scene_mesh].path, "/abs/head.obj") << "absolute paths are kept";
  EXPECT_EQ(moved.parts.at("skin").textures.at("albedo"), "../../looks/tex/skin.png");
  EXPECT_EQ(fs::path(resolveLookPath(moved, moved[P::env_path].path)).lexically_normal(),
            fs::path(resolveLookPath(look, look[P::env_path].path)).lexically_normal());
  EXPECT_EQ(rebaseLookPaths(look, "/proj/looks")[P::env_path].path, "../maps/studio.exr") << "same folder: unchanged";
}

TEST(Preset, OverridePathsAreRelativeToTheWorkingDirectory) {
  Look look;
  look.baseDir = "/somewhere/else";
  ASSERT_EQ(applyOverride("env.path=maps/x.exr", look), "");
  ASSERT_EQ(applyOverride("post.exposure=1", look), "");
  absolutizeOverridePaths({"env.path=maps/x.exr", "post.exposure=1"}, look);
  EXPECT_EQ(look[P::env_path].path, (fs::current_path() / "maps/x.exr").lexically_normal().string());
}
