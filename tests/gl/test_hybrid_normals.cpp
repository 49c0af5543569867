// Hybrid normal maps (spec 1.2.2): three diffuse normal maps, one per colour channel, and a
// specular normal map, bound to a scene object and read by shaders/common_hybrid_normals.glsl.
// Constant 1x1 maps make every channel's expected value a hand-computable constant.
#include <gtest/gtest.h>

#include <cmath>

#include "render/core/camera.h"
#include "render/core/environment.h"
#include "render/gl/environment_gpu.h"
#include "render/gl/frame_targets.h"
#include "render/gl/mesh.h"
#include "render/core/params.h"
#include "render/gl/pass_surface.h"
#include "render/core/preset.h"
#include "render/gl/scene.h"
#include "render/core/shading.h"
#include "shaders/common_constants.h"
#include "tests/gl_test.h"
#include "tests/test_looks.h"

using namespace eyetooth;

namespace {

constexpr int kSize = 48;

// A 1x1 float texture holding the encoded normal 0.5 + 0.5 n.
Texture2D normalTexture(glm::vec3 n) {
  n = glm::normalize(n);
  Texture2D t(GL_RGBA32F, 1, 1);
  const float px[4] = {0.5f + 0.5f * n.x, 0.5f + 0.5f * n.y, 0.5f + 0.5f * n.z, 1.0f};
  glTextureSubImage2D(t.id(), 0, 0, 0, 1, 1, GL_RGBA, GL_FLOAT, px);
  return t;
}

class HybridNormals : public test::GlTest {
protected:
  void SetUp() override {
    test::GlTest::SetUp();
    sphere_ = std::make_unique<GpuMesh>(makeUvSphere(1.0f, 128, 64));
    look_.setI(P::post_tonemap, 0);
    look_.setI(P::env_enabled, 0);
    look_.setV3(P::surface_diffuse_albedo, glm::vec3(1.0f));
    ASSERT_EQ(applyOverride("shading.debug_view=diffuse", look_), "");
    ASSERT_EQ(applyOverride("light0.position=0,0,1", look_), "");  // towards the camera
  }

  // Renders the sphere with the given maps (unit -> texture) and returns the centre pixel.
  glm::vec3 centre(const std::vector<TextureBinding>& maps, const EnvironmentGpu* env = nullptr) {
    Scene scene;
    scene.objects.push_back({sphere_.get(), glm::mat4(1.0f), ET_MATERIAL_GENERIC, "surface.frag", maps});
    scene.environment = env;
    targets_.ensure(kSize, kSize);
    runSurfacePass(shaders(), scene, Camera::fromLook(look_), look_, targets_);
    std::vector<float> px(size_t(kSize) * kSize * 4);
    glGetTextureImage(targets_.linear.id(), 0, GL_RGBA, GL_FLOAT, GLsizei(px.size() * 4), px.data());
    const float* c = &px[(size_t(kSize / 2) * kSize + kSize / 2) * 4];
    return {c[0], c[1], c[2]};
  }

  Look look_ = test::sphereLook();
  FrameTargets targets_;
  std::unique_ptr<GpuMesh> sphere_;  // per test: GL objects must die before the context
};

}  // namespace

TEST_F(HybridNormals, ChannelsShadeIndependentlyUnderAPointLight) {
  ASSERT_EQ(applyOverride("surface.normal_space=object", look_), "");
  // Object-space normals, constant over the sphere: R faces the light, G is 45 deg off, B 90.
  const Texture2D r = normalTexture({0, 0, 1}), g = normalTexture({1, 0, 1}), b = normalTexture({0, 1, 0});
  const glm::vec3 c = centre({{ET_TEX_NORMAL_DIFFUSE_R, r.id()}, {ET_TEX_NORMAL_DIFFUSE_G, g.id()},
                              {ET_TEX_NORMAL_DIFFUSE_B, b.id()}});
  // D_c = alpha_d,c * T(n_c . l), soft terminator (spec 1.2.1); RGBA16F target: 2^-11 relative.
  EXPECT_NEAR(c.r, shading::softTerminator(1.0), 2e-3);
  EXPECT_NEAR(c.g, shading::softTerminator(std::sqrt(0.5)), 2e-3);
  EXPECT_NEAR(c.b, shading::softTerminator(0.0), 2e-3);
  // Swapping two maps swaps exactly those two channels.
  const glm::vec3 s = centre({{ET_TEX_NORMAL_DIFFUSE_R, g.id()}, {ET_TEX_NORMAL_DIFFUSE_G, r.id()},
                              {ET_TEX_NORMAL_DIFFUSE_B, b.id()}});
  EXPECT_FLOAT_EQ(s.r, c.g);
  EXPECT_FLOAT_EQ(s.g, c.r);
  EXPECT_FLOAT_EQ(s.b, c.b);
}

TEST_F(HybridNormals, ChannelsShadeIndependentlyUnderTheEnvironment) {
  // Sky of radiance 1 above the horizon, black below: E_d(n) = (1 + n_y) / 2 exactly.
  Image sky(64, 32, 4);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 64; ++x) {
      float* p = sky.at(x, y);
      p[0] = p[1] = p[2] = y < 16 ? 1.0f : 0.0f;
      p[3] = 1.0f;
    }
  EnvironmentMap map;
  map.equirect = sky;
  map.source = "sky";
  EnvironmentGpu env;
  env.upload(shaders(), map);
  look_.setI(P::env_enabled, 1);
  look_.setI(P::light0_enabled, 0);
  ASSERT_EQ(applyOverride("surface.normal_space=object", look_), "");
  const Texture2D up = normalTexture({0, 1, 0}), down = normalTexture({0, -1, 0}), side = normalTexture({1, 0, 0});
  const glm::vec3 c = centre({{ET_TEX_NORMAL_DIFFUSE_R, up.id()}, {ET_TEX_NORMAL_DIFFUSE_G, down.id()},
                              {ET_TEX_NORMAL_DIFFUSE_B, side.id()}},
                             &env);
  // 0.02: cube texels (2.8 deg) straddling the horizon hold a mix of sky and ground.
  EXPECT_NEAR(c.r, 1.0, 0.02);
  EXPECT_NEAR(c.g, 0.0, 0.02);
  EXPECT_NEAR(c.b, 0.5, 0.02);
  // The CPU copy of E_d (EnvironmentGpu::diffuseAt) agrees, on every face; 0.03: nearest
  // texel (2.8 deg) of a function with slope 1/2 per radian.
  for (glm::vec3 n : {glm::vec3(0, 1, 0), glm::vec3(0, -1, 0), glm::vec3(1, 0, 0), glm::vec3(-1, 0, 0),
                      glm::vec3(0, 0, 1), glm::vec3(0, 0, -1), glm::vec3(0.6f, 0.8f, 0), glm::vec3(0, -0.6f, 0.8f)})
    EXPECT_NEAR(env.diffuseAt(n, look_).g, 0.5 * (1.0 + n.y), 0.03) << n.x << "," << n.y << "," << n.z;
}

TEST_F(HybridNormals, FlatTangentSpaceMapsEqualTheGeometryNormal) {
  const glm::vec3 none = centre({});
  const Texture2D flat = normalTexture({0, 0, 1});
  ASSERT_EQ(applyOverride("surface.normal_space=tangent", look_), "");
  const glm::vec3 mapped = centre({{ET_TEX_NORMAL_DIFFUSE_R, flat.id()}, {ET_TEX_NORMAL_DIFFUSE_G, flat.id()},
                                   {ET_TEX_NORMAL_DIFFUSE_B, flat.id()}, {ET_TEX_NORMAL_SPECULAR, flat.id()}});
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(mapped[i], none[i], 1e-3);
  // A tilted tangent-space normal changes the shading.
  const Texture2D tilted = normalTexture({0.7f, 0, 0.7f});
  const glm::vec3 t = centre({{ET_TEX_NORMAL_DIFFUSE_R, tilted.id()}});
  EXPECT_LT(t.r, none.r - 0.05f);
  EXPECT_NEAR(t.g, none.g, 1e-3);
}

TEST_F(HybridNormals, SpecularMapMovesOnlyTheSpecular) {
  ASSERT_EQ(applyOverride("surface.normal_space=object", look_), "");
  const Texture2D away = normalTexture({1, 0, 1});
  const glm::vec3 d0 = centre({}), d1 = centre({{ET_TEX_NORMAL_SPECULAR, away.id()}});
  for (int i = 0; i < 3; ++i) EXPECT_FLOAT_EQ(d0[i], d1[i]);  // diffuse view: unchanged
  ASSERT_EQ(applyOverride("shading.debug_view=specular", look_), "");
  const glm::vec3 s0 = centre({}), s1 = centre({{ET_TEX_NORMAL_SPECULAR, away.id()}});
  EXPECT_GT(s0.r, 10.0f * s1.r);  // the highlight at the centre leaves with the specular normal
}
