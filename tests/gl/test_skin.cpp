// The skin model (shaders/skin.frag, spec 1.4) against its CPU twin (shadeSkinPoint,
// render/core/cpu_reference.h) on an analytic sphere with synthetic hybrid maps: diffuse per
// channel, each specular lobe and their blend; every skin parameter moves pixels; skin pixels
// pass through the AO composite bit-identical.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <glm/gtc/matrix_transform.hpp>

#include "render/core/camera.h"
#include "render/core/cpu_reference.h"
#include "render/core/environment.h"
#include "render/core/material_constants.h"
#include "render/core/params.h"
#include "render/core/preset.h"
#include "render/core/shading.h"
#include "render/core/skin_color.h"
#include "render/gl/environment_gpu.h"
#include "render/gl/frame_targets.h"
#include "render/gl/mesh.h"
#include "render/gl/pass_surface.h"
#include "render/gl/renderer.h"
#include "render/gl/scene.h"
#include "shaders/common_constants.h"
#include "tests/gl_test.h"
#include "tests/image_compare.h"
#include "tests/test_looks.h"

using namespace eyetooth;
using eyetooth::test::CompareOptions;
using eyetooth::test::compareImages;

namespace {

constexpr int kSize = 96;
// The sphere turned 180 degrees about +y, so that u = 0.5 (the seam's opposite) faces the camera and
// the face regions at u = 0.5 (nose, lips) fall on the visible side.
const glm::dmat3 kTurn(glm::rotate(glm::dmat4(1.0), shading::kPi, glm::dvec3(0, 1, 0)));

// skin.frag's srgbToLinear.
double srgbDecode(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

Texture2D normalTexture(glm::vec3 n) {
  n = glm::normalize(n);
  Texture2D t(GL_RGBA32F, 1, 1);
  const float px[4] = {0.5f + 0.5f * n.x, 0.5f + 0.5f * n.y, 0.5f + 0.5f * n.z, 1.0f};
  glTextureSubImage2D(t.id(), 0, 0, 0, 1, 1, GL_RGBA, GL_FLOAT, px);
  return t;
}

// Object-space normals of the constant maps (null: no map, the geometry normal).
struct Maps {
  std::optional<glm::dvec3> nd[3], ns;
};

class SkinSphere : public test::GlTest {
protected:
  void SetUp() override {
    test::GlTest::SetUp();
    sphere_ = std::make_unique<GpuMesh>(makeUvSphere(1.0f, 256, 128));
    look_.setI(P::post_tonemap, 0);
    look_.setI(P::env_enabled, 0);
    for (const char* o : {"light0.type=point", "light0.position=1.5,1.2,3", "light0.intensity=10",
                          "skin.normal_space=object"})
      EXPECT_EQ(applyOverride(o, look_), "") << o;
  }

  Image gpu(const Maps& maps) {
    std::vector<Texture2D> tex;
    std::vector<TextureBinding> b;
    const int units[4] = {ET_TEX_NORMAL_DIFFUSE_R, ET_TEX_NORMAL_DIFFUSE_G, ET_TEX_NORMAL_DIFFUSE_B, ET_TEX_NORMAL_SPECULAR};
    tex.reserve(4);
    for (int i = 0; i < 4; ++i) {
      const auto& n = i < 3 ? maps.nd[i] : maps.ns;
      if (!n) continue;
      tex.push_back(normalTexture(glm::vec3(*n)));
      b.push_back({units[i], tex.back().id()});
    }
    Scene scene;
    SceneObject o{sphere_.get(), glm::mat4(glm::dmat4(kTurn)), ET_MATERIAL_SKIN, "skin.frag", b};
    o.group = "skin";
    scene.objects.push_back(o);
    targets_.ensure(kSize, kSize);
    runSurfacePass(shaders(), scene, Camera::fromLook(look_), look_, targets_);
    Image img(kSize, kSize, 4);
    std::vector<float> px(size_t(kSize) * kSize * 4);
    glGetTextureImage(targets_.linear.id(), 0, GL_RGBA, GL_FLOAT, GLsizei(px.size() * 4), px.data());
    for (int y = 0; y < kSize; ++y)  // GL rows run up; Image rows down
      for (int x = 0; x < kSize * 4; ++x) img.pixels[size_t(y) * kSize * 4 + x] = px[size_t(kSize - 1 - y) * kSize * 4 + x];
    return img;
  }

  // The CPU twin, ray-traced: debug_view diffuse/specular selects the term as on the GPU.
  Image cpu(const Maps& maps) {
    ReferenceOptions opt;
    const int view = look_.i(P::shading_debug_view);
    opt.diffuse = view != 2;
    opt.specular = view != 1;
    const Camera cam = Camera::fromLook(look_);
    Image img(kSize, kSize, 4);
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        glm::dvec3 o, d;
        cam.primaryRay(x + 0.5, y + 0.5, kSize, kSize, o, d);
        const double b = glm::dot(o, d), c = glm::dot(o, o) - 1.0, disc = b * b - c;
        float* px = img.at(x, y);
        if (disc < 0.0) continue;
        SkinPoint s;
        s.p = o + (-b - std::sqrt(disc)) * d;
        s.ng = glm::normalize(s.p);
        s.v = -d;
        const glm::dvec3 no = glm::transpose(kTurn) * s.ng;  // object space: makeUvSphere's uv
        double u = std::atan2(no.x, no.z) / (2.0 * shading::kPi);
        if (u < 0.0) u += 1.0;
        s.uv = {u, 1.0 - std::acos(glm::clamp(no.y, -1.0, 1.0)) / shading::kPi};
        for (int ch = 0; ch < 3; ++ch) s.nd[ch] = maps.nd[ch] ? glm::normalize(kTurn * *maps.nd[ch]) : s.ng;
        s.ns = maps.ns ? glm::normalize(kTurn * *maps.ns) : s.ng;
        const glm::dvec3 rgb = shadeSkinPoint(look_, s, opt);
        px[0] = float(rgb.r); px[1] = float(rgb.g); px[2] = float(rgb.b); px[3] = 1.0f;
      }
    return img;
  }

  void expectMatch(const Maps& maps, const std::string& name) {
    const Image g = gpu(maps), c = cpu(maps);
    const auto mask = test::sphereInteriorMask(look_, kSize, kSize);
    CompareOptions opt;
    // As for the reference sphere: relative 3% (floor 0.005 of radiance) between a 256x128
    // tessellation shaded in float into RGBA16F (2^-11 relative) and the analytic sphere in
    // double; the k = 100 lobe's edge moves by a fraction of a pixel: 1% of pixels may exceed.
    opt.relative = true;
    opt.relativeFloor = 0.005f;
    opt.failThreshold = 0.03f;
    opt.maxFailFraction = 0.01f;
    auto res = compareImages(g, c, opt, "skin_sphere_" + name, &mask);
    EXPECT_TRUE(res.pass) << name << ": " << res.summary();
    EXPECT_GT(res.compared, size_t(kSize * kSize / 4));
    float peak = 0.0f;  // the comparison is not of two black images
    for (size_t i = 0; i < c.pixels.size(); i += 4) peak = std::max(peak, c.pixels[i]);
    EXPECT_GT(peak, 0.01f) << name;  // specular peaks: about 0.02-0.05 (F(0) = 0.026)
  }

  Look look_ = test::sphereLook();
  FrameTargets targets_;
  std::unique_ptr<GpuMesh> sphere_;
};

const Maps kHybrid = [] {
  Maps m;  // red: towards the light, green: the geometry normal's neighbour, blue: tilted away
  m.nd[0] = glm::dvec3(0.3, 0.3, -1.0);  // object space, the sphere is turned: -z faces the camera
  m.nd[1] = glm::dvec3(0.0, 0.0, -1.0);
  m.nd[2] = glm::dvec3(-0.6, -0.2, -1.0);
  m.ns = glm::dvec3(0.15, 0.1, -1.0);
  return m;
}();

}  // namespace

TEST_F(SkinSphere, DiffuseWithoutMapsMatchesCpu) {
  ASSERT_EQ(applyOverride("shading.debug_view=diffuse", look_), "");
  expectMatch({}, "diffuse_geometry");
}

TEST_F(SkinSphere, DiffusePerChannelWithHybridMapsMatchesCpu) {
  ASSERT_EQ(applyOverride("shading.debug_view=diffuse", look_), "");
  ASSERT_EQ(applyOverride("skin.region_strength=0", look_), "");
  expectMatch(kHybrid, "diffuse_hybrid");
  // The three channels really see three different normals: their ratio is not the albedo's.
  const Image g = gpu(kHybrid);
  const glm::vec3 a = materialConstants(look_, "skin").albedo;
  const float* c = g.at(kSize / 2, kSize / 2);
  EXPECT_GT(std::abs(c[0] / a.r - c[2] / a.b), 0.05f);
}

TEST_F(SkinSphere, FaceRegionsMatchCpu) {
  ASSERT_EQ(applyOverride("shading.debug_view=diffuse", look_), "");
  ASSERT_EQ(applyOverride("skin.region_strength=0", look_), "");
  const Image uniform = gpu(kHybrid);
  ASSERT_EQ(applyOverride("skin.region_strength=2", look_), "");
  expectMatch(kHybrid, "diffuse_regions");
  // The nose and lip regions at u = 0.5 cover part of the visible side.
  const Image regions = gpu(kHybrid);
  int changed = 0;
  for (size_t i = 0; i < regions.pixels.size(); ++i) changed += std::abs(regions.pixels[i] - uniform.pixels[i]) > 0.01f;
  EXPECT_GT(changed, kSize * kSize / 20);
}

TEST_F(SkinSphere, EachSpecularLobeAndTheBlendMatchCpu) {
  ASSERT_EQ(applyOverride("shading.debug_view=specular", look_), "");
  for (const char* mix : {"0", "1", "0.35"}) {
    ASSERT_EQ(applyOverride(std::string("skin.specular_mix=") + mix, look_), "");
    expectMatch({}, std::string("specular_geometry_mix") + mix);
    expectMatch(kHybrid, std::string("specular_hybrid_mix") + mix);
  }
}

TEST_F(SkinSphere, AnAlbedoMapReplacesTheColourModel) {
  ASSERT_EQ(applyOverride("shading.debug_view=diffuse", look_), "");
  Texture2D albedo(GL_RGBA32F, 1, 1);
  const float texel[4] = {0.8f, 0.5f, 0.3f, 1.0f};  // sRGB-encoded, as a colour map
  glTextureSubImage2D(albedo.id(), 0, 0, 0, 1, 1, GL_RGBA, GL_FLOAT, texel);
  auto centre = [&] {
    Scene scene;
    SceneObject o{sphere_.get(), glm::mat4(glm::dmat4(kTurn)), ET_MATERIAL_SKIN, "skin.frag",
                  {{ET_TEX_ALBEDO, albedo.id()}}};
    o.group = "skin";
    scene.objects.push_back(o);
    targets_.ensure(kSize, kSize);
    runSurfacePass(shaders(), scene, Camera::fromLook(look_), look_, targets_);
    std::vector<float> px(size_t(kSize) * kSize * 4);
    glGetTextureImage(targets_.linear.id(), 0, GL_RGBA, GL_FLOAT, GLsizei(px.size() * 4), px.data());
    const float* c = &px[(size_t(kSize / 2) * kSize + kSize / 2) * 4];
    return glm::vec3(c[0], c[1], c[2]);
  };
  const glm::vec3 a = centre();
  ASSERT_EQ(applyOverride("skin.melanin=0.4", look_), "");
  ASSERT_EQ(applyOverride("skin.region_strength=2", look_), "");
  EXPECT_EQ(a, centre());  // neither the pigments nor the regions reach a mapped albedo
  // The channel ratios are the map's (linearized), the same normal lights all three.
  for (int c = 1; c < 3; ++c)
    EXPECT_NEAR(a[c] / a[0], srgbDecode(texel[c]) / srgbDecode(texel[0]), 2e-3) << c;
}

TEST_F(SkinSphere, EnvironmentOnBothTermsMatchesCpu) {
  look_.setI(P::env_enabled, 1);
  look_.setI(P::light0_enabled, 0);
  const EnvironmentMap map = makeStudioEnvironment();
  EnvironmentGpu env;
  env.upload(shaders(), map);
  const EnvironmentReference ref(map.equirect);
  // skin.frag and the twin, both through the environment, beauty (D + S).
  std::vector<Texture2D> tex;
  Scene scene;
  SceneObject o{sphere_.get(), glm::mat4(glm::dmat4(kTurn)), ET_MATERIAL_SKIN, "skin.frag", {}};
  o.group = "skin";
  scene.objects.push_back(o);
  scene.environment = &env;
  targets_.ensure(kSize, kSize);
  runSurfacePass(shaders(), scene, Camera::fromLook(look_), look_, targets_);
  std::vector<float> px(size_t(kSize) * kSize * 4);
  glGetTextureImage(targets_.linear.id(), 0, GL_RGBA, GL_FLOAT, GLsizei(px.size() * 4), px.data());
  const float* c = &px[(size_t(kSize / 2) * kSize + kSize / 2) * 4];
  SkinPoint s;
  s.p = {0, 0, 1};
  s.ng = s.ns = s.v = {0, 0, 1};
  s.nd[0] = s.nd[1] = s.nd[2] = s.ng;
  s.uv = {0.5, 0.5};
  ReferenceOptions ro;
  ro.environment = &ref;
  const glm::dvec3 want = shadeSkinPoint(look_, s, ro);
  // 4%: the GPU's E_d and E_k are prefiltered cube tables (docs/ENVIRONMENT.md), the twin
  // integrates the equirect map; the centre pixel is within half a pixel of n = v = +z.
  for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(c[ch], want[ch], 0.04 * want[ch] + 1e-3) << ch;
}

namespace {

// The default head, small: skin pixels (material AOV) of the linear image.
struct HeadFrame {
  Image linear, material;
};

HeadFrame renderHead(Renderer& r, const Look& look) {
  r.render(look, 160, 90);
  return {r.readLinear(look), r.readAov(Aov::MaterialId, look)};
}

// Sum over skin pixels of |a - b| per channel.
double skinDifference(const HeadFrame& a, const HeadFrame& b, size_t* skinPixels = nullptr) {
  double d = 0.0;
  size_t n = 0;
  for (int y = 0; y < a.linear.height; ++y)
    for (int x = 0; x < a.linear.width; ++x) {
      if (int(a.material.at(x, y)[0] + 0.5f) != ET_MATERIAL_SKIN) continue;
      ++n;
      for (int c = 0; c < 3; ++c) d += std::abs(a.linear.at(x, y)[c] - b.linear.at(x, y)[c]);
    }
  if (skinPixels) *skinPixels = n;
  return d;
}

}  // namespace

using SkinHead = test::GlTest;

TEST_F(SkinHead, SkinPixelsAreBitIdenticalWithAndWithoutAo) {
  Look look;
  look.setI(P::eye_texture_size, 256);
  Renderer r(shaders());
  const HeadFrame on = renderHead(r, look);
  look.setI(P::ao_enabled, 0);
  const HeadFrame off = renderHead(r, look);
  size_t n = 0;
  EXPECT_EQ(skinDifference(on, off, &n), 0.0);  // exactly: skin never receives SSAO (spec 1.4)
  EXPECT_GT(n, size_t(160 * 90 / 5));
  // ... while AO does change the frame elsewhere (teeth, eyes): the comparison can fail.
  double other = 0.0;
  for (size_t i = 0; i < on.linear.pixels.size(); ++i) other += std::abs(on.linear.pixels[i] - off.linear.pixels[i]);
  EXPECT_GT(other, 0.0);
}

TEST_F(SkinHead, EverySkinParameterMovesSkinPixels) {
  Look base;
  base.setI(P::eye_texture_size, 256);
  Renderer r(shaders());
  const HeadFrame ref = renderHead(r, base);
  for (const char* o : {"skin.albedo_mode=constant", "skin.melanin=0.2", "skin.melanin_blend=0.1",
                        "skin.haemoglobin=0.08", "skin.oxygenation=0.2", "skin.region_strength=0",
                        "skin.specular_exponent=10", "skin.specular_exponent_2=400", "skin.specular_mix=0.9",
                        "skin.specular_albedo=1", "skin.ior=1.6"}) {
    Look look = base;
    ASSERT_EQ(applyOverride(o, look), "") << o;
    const double d = skinDifference(ref, renderHead(r, look));
    EXPECT_GT(d, 0.5) << o;  // summed over ~5000 skin pixels: well above float noise (0)
  }
  Look c = base;  // diffuse_albedo moves pixels in constant mode
  ASSERT_EQ(applyOverride("skin.albedo_mode=constant", c), "");
  const HeadFrame c0 = renderHead(r, c);
  ASSERT_EQ(applyOverride("skin.diffuse_albedo=0.3,0.3,0.3", c), "");
  EXPECT_GT(skinDifference(c0, renderHead(r, c)), 0.5);
}
