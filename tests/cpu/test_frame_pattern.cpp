// Frame patterns, frame ranges and the turntable's per-frame look (app/export/).
#include <gtest/gtest.h>

#include "app/export/frame_pattern.h"
#include "app/export/turntable_settings.h"

namespace eyetooth {
namespace {

std::string expand(const std::string& pattern, int frame) {
  FramePattern p;
  EXPECT_EQ(p.parse(pattern), "") << pattern;
  return p.expand(frame);
}

std::string parseError(const std::string& pattern) {
  FramePattern p;
  return p.parse(pattern);
}

TEST(FramePattern, HashesPadToTheirCount) {
  EXPECT_EQ(expand("out/frame_####.exr", 7), "out/frame_0007.exr");
  EXPECT_EQ(expand("f_#.png", 7), "f_7.png");
  EXPECT_EQ(expand("f_##.png", 120), "f_120.png");  // wider than the padding: written in full
  EXPECT_EQ(expand("####.exr", 1), "0001.exr");
}

TEST(FramePattern, PrintfTokens) {
  EXPECT_EQ(expand("f_%04d.exr", 12), "f_0012.exr");
  EXPECT_EQ(expand("f_%d.exr", 12), "f_12.exr");
  EXPECT_EQ(expand("f_%3d.exr", 5), "f_005.exr");  // %Nd pads with zeros too: file names never hold spaces
  EXPECT_EQ(expand("100%%_%02d.png", 3), "100%_03.png");
}

TEST(FramePattern, WithoutTokenIsTheName) {
  FramePattern p;
  ASSERT_EQ(p.parse("still.exr"), "");
  EXPECT_FALSE(p.hasToken());
  EXPECT_EQ(p.expand(5), "still.exr");
}

TEST(FramePattern, PrefixAndSuffix) {
  FramePattern p;
  ASSERT_EQ(p.parse("out/a_%04d.b.exr"), "");
  EXPECT_EQ(p.prefix(), "out/a_");
  EXPECT_EQ(p.suffix(), ".b.exr");
  EXPECT_EQ(p.padding(), 4);
}

TEST(FramePattern, Rejects) {
  EXPECT_NE(parseError(""), "");
  EXPECT_NE(parseError("f_##_##.exr").find("more than one frame token"), std::string::npos);
  EXPECT_NE(parseError("f_#_%d.exr").find("more than one frame token"), std::string::npos);
  EXPECT_NE(parseError("f_%s.exr").find("unsupported '%'"), std::string::npos);
  EXPECT_NE(parseError("f_%.exr").find("unsupported '%'"), std::string::npos);
  EXPECT_NE(parseError("f_%010d.exr").find("1..9"), std::string::npos);
  EXPECT_NE(parseError("f_%00d.exr").find("1..9"), std::string::npos);
  EXPECT_NE(parseError("f_##########.exr").find("1..9"), std::string::npos);
  EXPECT_NE(parseError("take_##/f.exr").find("file name"), std::string::npos);
}

TEST(FrameRange, Parses) {
  FrameRange r;
  ASSERT_EQ(parseFrameRange("1-120", r), "");
  EXPECT_EQ(r.first, 1);
  EXPECT_EQ(r.last, 120);
  EXPECT_EQ(r.count(), 120);
  ASSERT_EQ(parseFrameRange("7", r), "");
  EXPECT_EQ(r.first, 7);
  EXPECT_EQ(r.last, 7);
  ASSERT_EQ(parseFrameRange("5-5", r), "");
  EXPECT_EQ(r.count(), 1);
}

TEST(FrameRange, Rejects) {
  FrameRange r{3, 4};
  for (const char* bad : {"", "0-5", "5-2", "-3", "1-", "a-b", "1-2-3", "1.5-3", " 1-3", "1-2000000", "99999999999"}) {
    EXPECT_NE(parseFrameRange(bad, r), "") << bad;
    EXPECT_EQ(r.first, 3) << "left untouched on error: " << bad;
  }
  int n = 9;
  EXPECT_EQ(parseFrameCount("120", n), "");
  EXPECT_EQ(n, 120);
  for (const char* bad : {"0", "-1", "x", "", "1e3", "2000000"}) EXPECT_NE(parseFrameCount(bad, n), "") << bad;
}

TurntableSettings settings(TurnTarget t, int frames) {
  TurntableSettings s;
  s.turn = t;
  s.frames = frames;
  s.range = {1, frames};
  s.outputs = {"f_####.exr"};
  return s;
}

TEST(Turntable, FrameAnglesCloseTheCircle) {
  TurntableSettings s = settings(TurnTarget::Model, 4);
  EXPECT_EQ(frameAngleDeg(s, 1), 0.0);
  EXPECT_EQ(frameAngleDeg(s, 2), 90.0);
  EXPECT_EQ(frameAngleDeg(s, 5), 0.0);  // exactly: 360·4/4 wraps to 0
  for (int n : {3, 7, 24, 120, 1000}) {
    s.frames = n;
    EXPECT_EQ(frameAngleDeg(s, n + 1), 0.0) << n;
  }
  s.frames = 4;
  s.clockwise = true;
  EXPECT_EQ(frameAngleDeg(s, 2), -90.0);
  s.angleDeg = 90.0;
  s.clockwise = false;
  EXPECT_EQ(frameAngleDeg(s, 3), 45.0);
}

TEST(Turntable, FrameLookTurnsOneThing) {
  Look base;  // explicit camera and light: independent of the table's defaults
  base.setF(P::scene_rotation_y, 30.0f);
  base.setV3(P::camera_position, glm::vec3(0, 0, 4));
  base.setV3(P::camera_target, glm::vec3(0));
  base.setV3(P::light0_position, glm::vec3(1, 2, 3));
  TurntableSettings s = settings(TurnTarget::Model, 4);
  EXPECT_EQ(frameLook(base, s, 1), base);
  EXPECT_EQ(frameLook(base, s, 5), base);  // bit-identical: the 360° frame equals frame 1
  Look l = frameLook(base, s, 2);
  EXPECT_FLOAT_EQ(l.f(P::scene_rotation_y), 120.0f);
  l.setF(P::scene_rotation_y, 30.0f);
  EXPECT_EQ(l, base) << "only scene.rotation_y changes";
  EXPECT_FLOAT_EQ(frameLook(base, s, 4).f(P::scene_rotation_y), 300.0f);

  s.turn = TurnTarget::Environment;
  EXPECT_FLOAT_EQ(frameLook(base, s, 3).f(P::env_rotation), 180.0f);

  s.turn = TurnTarget::Camera;  // camera at (0,0,4) looking at the origin
  const glm::vec3 c = frameLook(base, s, 2).v3(P::camera_position);  // +90° about +y: +z -> +x
  EXPECT_NEAR(c.x, 4.0f, 1e-5f);
  EXPECT_NEAR(c.z, 0.0f, 1e-5f);
  s.axis = 'x';
  const glm::vec3 cx = frameLook(base, s, 2).v3(P::camera_position);  // +90° about +x: +z -> -y
  EXPECT_NEAR(cx.y, -4.0f, 1e-5f);

  s.turn = TurnTarget::Light;
  s.axis = 'y';
  const glm::vec3 p0 = base.v3(P::light0_position);
  const glm::vec3 p = frameLook(base, s, 3).v3(P::light0_position);  // 180° about y
  EXPECT_NEAR(p.x, -p0.x, 1e-5f);
  EXPECT_NEAR(p.y, p0.y, 1e-6f);
  EXPECT_NEAR(p.z, -p0.z, 1e-5f);
}

TEST(Turntable, Settings) {
  TurntableSettings s = settings(TurnTarget::Model, 4);
  EXPECT_EQ(validateSettings(s), "");
  s.axis = 'x';
  EXPECT_NE(validateSettings(s).find("about y only"), std::string::npos);
  s.turn = TurnTarget::Camera;
  EXPECT_EQ(validateSettings(s), "");
  s.supersample = 5;
  EXPECT_NE(validateSettings(s), "");
  s.supersample = 4;
  s.width = 8192;
  EXPECT_NE(validateSettings(s).find("supersample"), std::string::npos);
  s.width = 64;
  s.compression = "lzw";
  EXPECT_NE(validateSettings(s).find("compression"), std::string::npos);
  s.compression = "dwaa:45";
  s.resume = s.overwrite = true;
  EXPECT_NE(validateSettings(s).find("exclude"), std::string::npos);
}

TEST(Turntable, ManifestBesideTheFrames) {
  auto m = [](const std::string& pattern) {
    FramePattern p;
    EXPECT_EQ(p.parse(pattern), "");
    return manifestPathFor(p);
  };
  EXPECT_EQ(m("out/frame_####.exr"), "out/frame.manifest.json");
  EXPECT_EQ(m("out/shot.%04d.png"), "out/shot.manifest.json");
  EXPECT_EQ(m("out/####.exr"), "out/turntable.manifest.json");
  EXPECT_EQ(m("still.exr"), "still.manifest.json");
}

TEST(Turntable, FarmTasksWriteFragmentsNamedByTheirRange) {
  FramePattern p;
  ASSERT_EQ(p.parse("out/frame_####.exr"), "");
  EXPECT_EQ(fragmentManifestPathFor(p, {31, 60}), "out/frame.manifest.0031-0060.json");
  FramePattern wide;
  ASSERT_EQ(wide.parse("out/f_%06d.png"), "");
  EXPECT_EQ(fragmentManifestPathFor(wide, {1, 2}), "out/f.manifest.000001-000002.json") << "padded as the frames";
  TurntableSettings s;
  s.frames = 120;
  s.range = {1, 120};
  EXPECT_FALSE(isPartialRange(s));
  EXPECT_EQ(turntableManifestPath(s, p), "out/frame.manifest.json");
  s.range = {1, 130};  // past N (a loop's extra frames) still holds the whole sequence
  EXPECT_FALSE(isPartialRange(s));
  s.range = {61, 120};
  EXPECT_TRUE(isPartialRange(s));
  EXPECT_EQ(turntableManifestPath(s, p), "out/frame.manifest.0061-0120.json");
  s.manifestPath = "elsewhere.json";
  EXPECT_EQ(turntableManifestPath(s, p), "elsewhere.json") << "--manifest wins";
}

TEST(Turntable, TaskRangesCoverTheSequenceOnce) {
  for (int frames : {1, 7, 120, 121})
    for (int per : {1, 10, 30, 200}) {
      std::vector<int> seen(size_t(frames) + 1, 0);
      const int tasks = (frames + per - 1) / per;
      for (int k = 1; k <= tasks; ++k) {
        FrameRange r;
        ASSERT_EQ(taskFrameRange(frames, per, k, r), "") << frames << " " << per << " " << k;
        EXPECT_LE(r.count(), per);
        for (int f = r.first; f <= r.last; ++f) ++seen[size_t(f)];
      }
      for (int f = 1; f <= frames; ++f) EXPECT_EQ(seen[size_t(f)], 1) << "frame " << f << " of " << frames << " / " << per;
      FrameRange r;
      EXPECT_NE(taskFrameRange(frames, per, tasks + 1, r), "") << "a task past the last chunk";
      EXPECT_NE(taskFrameRange(frames, per, 0, r), "");
    }
  FrameRange r;
  EXPECT_EQ(taskFrameRange(120, 30, 4, r), "");
  EXPECT_EQ(r.first, 91);
  EXPECT_EQ(r.last, 120);
  EXPECT_NE(taskFrameRange(120, 30, 5, r).find("tasks 1..4"), std::string::npos);
}

TEST(Turntable, PixelHashFollowsWhatDecidesPixels) {
  Look base;
  TurntableSettings s = settings(TurnTarget::Model, 4);
  const std::string h = pixelSettingsHash(base, s);
  EXPECT_EQ(h.size(), 16u);
  EXPECT_EQ(h, pixelSettingsHash(base, s));
  TurntableSettings t = s;
  t.outputs = {"other_%d.png"};
  t.range = {2, 3};
  t.async = false;
  EXPECT_EQ(h, pixelSettingsHash(base, t)) << "outputs, range and readback path do not change pixels";
  t.frames = 5;
  EXPECT_NE(h, pixelSettingsHash(base, t));
  Look other = base;
  other.setF(P::post_exposure, 1.0f);
  EXPECT_NE(h, pixelSettingsHash(other, s));
  EXPECT_EQ(fnv1a64Hex(""), "cbf29ce484222325");  // the FNV-1a 64 offset basis
}

}  // namespace
}  // namespace eyetooth

namespace eyetooth {

TEST(Turntable, BlendshapeRampsAnimateWeightsFromFirstToLastFrame) {
  TurntableSettings s;
  s.frames = 5;
  BlendshapeRamp r;
  ASSERT_EQ(parseBlendshapeRamp("mouthSmile_L=0:0.8", r), "");
  s.blendshapes.push_back(r);
  const Look base;
  EXPECT_FLOAT_EQ(frameLook(base, s, 1).blendshapes.at("mouthSmile_L"), 0.0f);
  EXPECT_FLOAT_EQ(frameLook(base, s, 3).blendshapes.at("mouthSmile_L"), 0.4f);
  EXPECT_FLOAT_EQ(frameLook(base, s, 5).blendshapes.at("mouthSmile_L"), 0.8f);
  EXPECT_EQ(frameLook(base, s, 5).blendshapes.at("jawOpen"), base.blendshapes.at("jawOpen"));  // others untouched
  ASSERT_EQ(parseBlendshapeRamp("jawOpen=0.3", r), "");
  EXPECT_FLOAT_EQ(r.from, 0.3f);
  EXPECT_FLOAT_EQ(r.to, 0.3f);
  EXPECT_NE(parseBlendshapeRamp("jawOpen", r), "");
  EXPECT_NE(parseBlendshapeRamp("jawOpen=0:9", r), "");
  EXPECT_NE(parseBlendshapeRamp("=0:1", r), "");
  for (const char* bad : {"jawOpen=0x1", "jawOpen=inf", "jawOpen=nan", "jawOpen= 0.5", "jawOpen=0:1e400", "jawOpen=0.5:"})
    EXPECT_NE(parseBlendshapeRamp(bad, r), "") << bad << ": plain decimal numbers only";
  ASSERT_EQ(parseBlendshapeRamp("jawOpen=-0.5:1e0", r), "");
  EXPECT_FLOAT_EQ(r.from, -0.5f);
}

}  // namespace eyetooth
