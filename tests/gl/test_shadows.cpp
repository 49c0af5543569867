// Shadow maps (render/gl/pass_shadow.h, shaders/common_shadow.glsl): a square occluder over a
// ground plane darkens exactly the region a CPU ray test puts in its shadow, for a directional
// and a point light; lit pixels are unchanged by shadows (no acne); the convex reference sphere
// does not shadow itself; every shadow parameter moves pixels.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "render/core/camera.h"
#include "render/core/framing.h"
#include "render/core/image_metrics.h"
#include "render/core/scene_parts.h"
#include "render/core/params.h"
#include "render/core/preset.h"
#include "tests/gl_test.h"
#include "tests/test_looks.h"

using namespace eyetooth;

namespace {

constexpr float kGround = 60.0f;    // ground quad half-size, mm (y = 0)
constexpr float kOccluder = 12.0f;  // occluder square half-size, mm
constexpr float kHeight = 25.0f;    // occluder height above the ground, mm
constexpr int kW = 200, kH = 150;

// Ground and occluder as an OBJ (two parts, both the generic model, or both skin: named
// "skin_ground", "skin_occluder").
std::string writeOccluderScene(const std::string& prefix = "") {
  const std::string dir = std::string(EYETOOTH_TEST_OUTPUT_DIR) + "/shadows";
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/" + prefix + "occluder.obj";
  std::ofstream f(path);
  const float g = kGround, o = kOccluder, h = kHeight;
  f << "o " << prefix << "ground\nv " << -g << " 0 " << -g << "\nv " << g << " 0 " << -g << "\nv " << g << " 0 " << g << "\nv " << -g
    << " 0 " << g << "\nvn 0 1 0\nf 4//1 3//1 2//1 1//1\n";
  f << "o " << prefix << "occluder\nv " << -o << " " << h << " " << -o << "\nv " << o << " " << h << " " << -o << "\nv " << o << " "
    << h << " " << o << "\nv " << -o << " " << h << " " << o << "\nvn 0 1 0\nf 8//2 7//2 6//2 5//2\n";
  return path;
}

Look occluderLook(const std::string& mesh) {
  Look look;
  for (const char* a : {"env.enabled=false", "ao.enabled=false", "scene.units=mm", "light0.softness=1",
                        "camera.position=0,160,110", "camera.target=0,0,0", "camera.fov=40",
                        "surface.specular_albedo=0"})
    EXPECT_EQ(applyOverride(a, look), "") << a;
  look[P::scene_mesh].path = mesh;
  return look;
}

struct Classified {
  int shadowed = 0, lit = 0, wrongShadowed = 0, wrongLit = 0;
};

// Each ground pixel well inside (or outside) the occluder's shadow by more than the penumbra
// plus the filter's 2 texels must be dark (or keep its unshadowed value within 1 %).
// `towardsLight(p)`: unit direction from ground point p to the light.
// `extraMm`: a wider margin (skin's half-resolution shadow mask reaches 1.5 pixels).
template <class F>
Classified classify(const Look& look, const Image& shadowed, const Image& unshadowed, F towardsLight,
                    float penumbraPerMm, float texelMm, float extraMm = 0.0f) {
  const Camera cam = Camera::fromLook(look);
  Classified c;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      glm::dvec3 o, d;
      cam.primaryRay(x + 0.5, y + 0.5, kW, kH, o, d);
      if (d.y >= 0.0) continue;
      // The occluder itself in front: not a ground pixel.
      const double to = (kHeight - o.y) / d.y;
      const glm::dvec3 qo = o + to * d;
      if (std::abs(qo.x) < kOccluder + 1 && std::abs(qo.z) < kOccluder + 1) continue;
      const glm::dvec3 p = o + (-o.y / d.y) * d;
      if (std::abs(p.x) > kGround - 2 || std::abs(p.z) > kGround - 2) continue;
      const glm::dvec3 l = towardsLight(p);
      const double t = kHeight / l.y;
      const glm::dvec3 q = p + t * l;  // where the ray to the light crosses the occluder's plane
      const double inside = std::min(kOccluder - std::abs(q.x), kOccluder - std::abs(q.z));  // > 0: blocked
      const double margin = penumbraPerMm * t + 2.5 * texelMm + extraMm;
      const float s = shadowed.at(x, y)[1], u = unshadowed.at(x, y)[1];
      if (inside > margin) {
        ++c.shadowed;
        if (s > 0.02f * u) ++c.wrongShadowed;
      } else if (inside < -margin) {
        ++c.lit;
        if (std::abs(s - u) > 0.01f * u + 1e-6f) ++c.wrongLit;
      }
    }
  return c;
}

}  // namespace

class ShadowGl : public test::GlTest {};

namespace {

// Renders the diffuse AOV with shadows, then with `unshadow` applied, and classifies.
template <class F>
Classified renderAndClassify(ShaderLibrary& shaders, Look look, const char* unshadow, F towardsLight,
                             float penumbraPerMm, float texelMm, float extraMm = 0.0f) {
  Renderer r(shaders);
  r.render(look, kW, kH);
  const Image on = r.readAov(Aov::Diffuse, look);
  EXPECT_EQ(applyOverride(unshadow, look), "");
  r.render(look, kW, kH);
  const Image off = r.readAov(Aov::Diffuse, look);
  return classify(look, on, off, towardsLight, penumbraPerMm, texelMm, extraMm);
}

// The occluder's shadow covers about 700 ground pixels at 200x150 (measured), some 400 of them
// farther than the margin inside; the rest of the ground (~15000 pixels) is lit.
void expectExactlyTheShadow(const Classified& c) {
  EXPECT_GT(c.shadowed, 300);
  EXPECT_GT(c.lit, 5000);
  EXPECT_LE(c.wrongShadowed, c.shadowed / 200) << "shadowed pixels left lit";
  EXPECT_EQ(c.wrongLit, 0) << "lit ground changed by shadowing (acne or a misplaced shadow)";
}

}  // namespace

TEST_F(ShadowGl, DirectionalLightDarkensExactlyTheOccludersShadow) {
  Look look = occluderLook(writeOccluderScene());
  ASSERT_EQ(applyOverride("light0.position=0.35,1,-0.3", look), "");
  const glm::dvec3 l = glm::normalize(glm::dvec3(0.35, 1, -0.3));
  // The map covers the scene's bounding sphere: half the diagonal of ground and occluder.
  const float texelMm = 2.0f * std::sqrt(2.0f * kGround * kGround + kHeight * kHeight / 4) / 2048.0f;
  // light0.softness = 1 deg: the penumbra widens by 2 tan(0.5 deg) per mm below the occluder.
  expectExactlyTheShadow(renderAndClassify(shaders(), look, "shadow.enabled=false",
                                           [&](const glm::dvec3&) { return l; },
                                           float(2.0 * std::tan(glm::radians(0.5))), texelMm));
}

TEST_F(ShadowGl, PointLightDarkensExactlyTheOccludersShadow) {
  Look look = occluderLook(writeOccluderScene());
  for (const char* a : {"light0.type=point", "light0.position=-20,140,-40", "light0.intensity=10000"})
    ASSERT_EQ(applyOverride(a, look), "") << a;
  const glm::dvec3 lp(-20, 140, -40);
  // A point source subtends light0.softness from the scene centre (~150 mm away) and the
  // occluder is ~115 mm from it, so the penumbra per mm is 150/115 = 1.3 times the directional
  // one. Texels at the ground (~150 mm from the light, a ~90 deg cone) are under 0.15 mm: 0.2 is generous.
  expectExactlyTheShadow(renderAndClassify(shaders(), look, "light0.shadow=false",
                                           [&](const glm::dvec3& p) { return glm::normalize(lp - p); },
                                           float(2.0 * std::tan(glm::radians(0.5))) * 1.3f, 0.2f));
}

// Skin takes its shadows from a half-resolution mask (shadow.skin_resolution = half,
// render/gl/pass_shadow_mask.h) or per pixel (full). Ground and occluder are skin here, the light
// puts the occluder's shadow on the ground seen right below its near edge: the ground's shadow
// is exact either way (half: within the mask's reach of 1.5 pixels, ~1.2 mm here), and the
// occluder's top, lit everywhere, takes no shadow from the ground beside it on screen (the
// upsample weighs texels by distance and normal; a plain bilinear one darkens its edge).
TEST_F(ShadowGl, SkinsShadowMaskKeepsTheShadowAndTheLitEdgeBesideIt) {
  Look look = occluderLook(writeOccluderScene("skin_"));
  for (const char* a : {"light0.position=0.35,1,0.24", "skin.specular_albedo=0", "skin.region_strength=0"})
    ASSERT_EQ(applyOverride(a, look), "") << a;
  const glm::dvec3 l = glm::normalize(glm::dvec3(0.35, 1, 0.24));
  const float texelMm = 2.0f * std::sqrt(2.0f * kGround * kGround + kHeight * kHeight / 4) / 2048.0f;
  const float pixelMm = 1.2f;  // the ground's footprint of a pixel at 200x150 (camera 194 mm away, fov 40, 55 deg down)
  const Camera cam = Camera::fromLook(look);
  for (const char* resolution : {"full", "half"}) {
    SCOPED_TRACE(resolution);
    Look l2 = look;
    ASSERT_EQ(applyOverride(std::string("shadow.skin_resolution=") + resolution, l2), "");
    Renderer r(shaders());
    r.render(l2, kW, kH);
    const Image on = r.readAov(Aov::Diffuse, l2);
    Look unshadowed = l2;
    ASSERT_EQ(applyOverride("shadow.enabled=false", unshadowed), "");
    r.render(unshadowed, kW, kH);
    const Image off = r.readAov(Aov::Diffuse, unshadowed);
    const bool half = std::string(resolution) == "half";
    const Classified c = classify(l2, on, off, [&](const glm::dvec3&) { return l; },
                                  float(2.0 * std::tan(glm::radians(0.5))), texelMm, half ? 1.5f * pixelMm : 0.0f);
    EXPECT_GT(c.shadowed, 120);  // full: ~320, half: ~170 farther than the margin inside
    EXPECT_GT(c.lit, 5000);
    EXPECT_LE(c.wrongShadowed, c.shadowed / 100) << "shadowed pixels left lit";
    EXPECT_EQ(c.wrongLit, 0) << "lit ground changed by shadowing";
    // The occluder's top, more than a third of a pixel's footprint (0.8 mm up there) inside its edge.
    int top = 0, darkened = 0, edge = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        glm::dvec3 o, d;
        cam.primaryRay(x + 0.5, y + 0.5, kW, kH, o, d);
        const glm::dvec3 q = o + ((kHeight - o.y) / d.y) * d;
        const double inside = std::min(kOccluder - std::abs(q.x), kOccluder - std::abs(q.z));
        if (inside < 0.3) continue;
        ++top;
        const float s = on.at(x, y)[1], u = off.at(x, y)[1];
        if (std::abs(s - u) > 0.01f * u + 1e-6f) ++darkened;
        // Next to the ground in the shadow on screen: the pixel 2 rows below sees the ground.
        if (inside < 2.0 && std::abs(q.x) < kOccluder - 2.0 && q.z > 0.0) ++edge;
      }
    EXPECT_GT(top, 400);
    EXPECT_GT(edge, 20) << "the test's light no longer puts the shadow beside the near edge";
    EXPECT_EQ(darkened, 0) << "the occluder's lit top took the ground's shadow";
  }
}

// On the default head the mask (half) and the per-pixel filter (full) give the same picture but
// for slivers of skin thinner than two pixels (the lids' rims, the caruncles, nostril edges) and
// penumbrae a pixel softer (and less noisy): measured at 320x180, SSIM 0.9955 on the skin, 5.7 %
// of its pixels more than 2 % apart (all along the nose's and lips' shadow edges), 0.55 % apart
// on average (at 640x360: 0.9979, 3.2 %, 0.27 %). A map's visibility lost or swapped moves the
// mean by several %. The mask is used: some skin pixels do move.
TEST_F(ShadowGl, SkinsShadowMaskMatchesPerPixelShadowsOnTheHead) {
  Look half;
  half.setI(P::eye_texture_size, 256);
  ASSERT_EQ(applyOverride("shadow.skin_resolution=half", half), "");
  Look full = half;
  ASSERT_EQ(applyOverride("shadow.skin_resolution=full", full), "");
  Renderer r(shaders());
  const int w = 320, h = 180;
  r.render(full, w, h);
  const Image a = r.readLinear(full), materials = r.readAov(Aov::MaterialId, full);
  r.render(half, w, h);
  const Image b = r.readLinear(half);
  std::vector<uint8_t> skin(size_t(w) * h, 0);
  int skinPixels = 0, apart = 0, moved = 0;
  double meanRelative = 0.0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (materialIdAt(materials, x, y) != ET_MATERIAL_SKIN) continue;
      skin[size_t(y) * w + x] = 1;
      ++skinPixels;
      float d = 0.0f;
      for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(a.at(x, y)[c] - b.at(x, y)[c]) / std::max(a.at(x, y)[c], 1e-3f));
      if (d > 0.02f) ++apart;
      if (d > 1e-4f) ++moved;
      meanRelative += d;
    }
  meanRelative /= std::max(skinPixels, 1);
  EXPECT_GT(skinPixels, 10000);
  const ImageMetrics m = compareImages(a, b, skin);
  EXPECT_GT(m.ssim, 0.993);
  EXPECT_LT(apart, skinPixels / 12) << "skin pixels more than 2 % apart of " << skinPixels;
  EXPECT_LT(meanRelative, 0.01);
  EXPECT_GT(moved, 50) << "shadow.skin_resolution changes nothing: the mask is not used";
  std::printf("mask vs per pixel: ssim %.5f, %d of %d skin pixels > 2 %% apart, %d moved, mean %.5f\n", m.ssim, apart, skinPixels, moved, meanRelative);
}

TEST_F(ShadowGl, TheConvexSphereDoesNotShadowItsLitSide) {
  Look look = test::sphereLook();
  ASSERT_EQ(applyOverride("light0.position=1,0.6,0.4", look), "");
  Renderer r(shaders());
  r.render(look, 128, 128);
  const Image on = r.readLinear(look);
  ASSERT_EQ(applyOverride("shadow.enabled=false", look), "");
  r.render(look, 128, 128);
  const Image off = r.readLinear(look);
  const std::vector<unsigned char> mask = test::sphereInteriorMask(look, 128, 128);
  int compared = 0, differ = 0;
  for (int i = 0; i < 128 * 128; ++i) {
    if (!mask[size_t(i)]) continue;
    ++compared;
    for (int ch = 0; ch < 3; ++ch)
      if (std::abs(on.pixels[size_t(i) * 4 + ch] - off.pixels[size_t(i) * 4 + ch]) >
          0.002f * off.pixels[size_t(i) * 4 + ch] + 1e-5f) {
        ++differ;
        break;
      }
  }
  EXPECT_GT(compared, 5000);
  EXPECT_EQ(differ, 0) << "self-shadowing (acne or a terminator artefact) on the convex sphere";
}

// On the default head (the nose, lids and lips cast; the studio's key is the environment's
// dominant light), each parameter changes at least 20 pixels by more than 0.5 %.
TEST_F(ShadowGl, EveryShadowParameterMovesPixels) {
  Look base;
  base.setI(P::eye_texture_size, 256);
  Renderer r(shaders());
  const int w = 192, h = 144;
  r.render(base, w, h);
  const Image ref = r.readLinear(base);
  for (const char* a : {"shadow.enabled=false", "light0.shadow=false", "light0.softness=12", "shadow.resolution=256",
                        "shadow.bias=20", "shadow.normal_offset=20", "shadow.environment=0",
                        "shadow.environment_softness=2", "shadow.eyelash_opacity=0"}) {
    Look look = base;
    ASSERT_EQ(applyOverride(a, look), "") << a;
    r.render(look, w, h);
    const Image img = r.readLinear(look);
    int moved = 0;
    for (size_t i = 0; i < img.pixels.size(); i += 4)
      for (size_t c = 0; c < 3; ++c)
        if (std::abs(img.pixels[i + c] - ref.pixels[i + c]) > 0.005f * ref.pixels[i + c] + 1e-5f) {
          ++moved;
          break;
        }
    EXPECT_GE(moved, 20) << a << " moves no pixel";
  }
}

// The lashes' strands cast a faint shadow on the eye (shadow.eyelash_opacity): with the key
// light grazing over the upper lid, the eyeball's diffuse darkens a little, more at full opacity.
TEST_F(ShadowGl, EyelashesCastAFaintShadowOnTheEye) {
  Look look;
  look.setI(P::eye_texture_size, 256);
  for (const char* a : {"env.enabled=false", "ao.enabled=false", "light0.position=0.3,1.2,1", "light0.softness=1"})
    ASSERT_EQ(applyOverride(a, look), "") << a;
  SceneBuilder b;
  ASSERT_EQ(applyView(b.build(look), "eye_right", 4.0f / 3.0f, look), "");
  Renderer r(shaders());
  auto eyeDiffuse = [&](const char* opacity) {
    Look l = look;
    EXPECT_EQ(applyOverride(std::string("shadow.eyelash_opacity=") + opacity, l), "");
    r.render(l, 160, 120);
    const Image mat = r.readAov(Aov::MaterialId, l), d = r.readAov(Aov::Diffuse, l);
    double sum = 0.0;
    int n = 0;
    for (int y = 0; y < 120; ++y)
      for (int x = 0; x < 160; ++x) {
        const int m = int(mat.at(x, y)[0] + 0.5f);
        if (m != ET_MATERIAL_SCLERA && m != ET_MATERIAL_IRIS) continue;
        sum += d.at(x, y)[1];
        ++n;
      }
    EXPECT_GT(n, 500);
    return sum / std::max(n, 1);
  };
  const double none = eyeDiffuse("0"), faint = eyeDiffuse("0.5"), full = eyeDiffuse("1");
  EXPECT_LT(faint, 0.995 * none) << "lashes cast no shadow on the eye";
  EXPECT_GT(faint, 0.8 * none) << "lash shadows are not faint";
  EXPECT_LT(full, faint);
}
