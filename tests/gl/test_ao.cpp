// Screen-space AO and the composite, on synthetic depth and normal inputs: the
// passes' explicit inputs (FrameTargets::depth, ::normalMaterial) are filled
// from analytic surfaces, so the expected values are known.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "render/gl/frame_targets.h"
#include "render/core/params.h"
#include "render/gl/pass_ao.h"
#include "render/gl/pass_composite.h"
#include "shaders/common_constants.h"
#include "tests/gl_test.h"

using namespace eyetooth;

namespace {

constexpr int kW = 96, kH = 96;

struct Synthetic {
  glm::mat4 proj = glm::perspective(glm::radians(40.0f), 1.0f, 1.0f, 1000.0f);
  glm::mat4 view{1.0f};  // camera at the origin looking down -z
  FrameTargets t;

  // Fills depth/normal from a height field surface z = -60 + f(x) seen head on,
  // f given as a function of view-space x (mm), with its slope for the normal.
  template <class F>
  void fill(F surface, int material) {
    t.ensure(kW, kH);
    std::vector<float> depth(kW * kH), nm(kW * kH * 4);
    const glm::mat4 inv = glm::inverse(proj);
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        // the view ray through the pixel centre, intersected with the surface by fixed-point iteration
        const glm::vec4 ndc((x + 0.5f) / kW * 2 - 1, (y + 0.5f) / kH * 2 - 1, 1, 1);
        glm::vec4 far = inv * ndc;
        const glm::vec3 dir = glm::normalize(glm::vec3(far) / far.w);
        float t = 60.0f;
        float slope = 0.0f;
        for (int i = 0; i < 50; ++i) {
          const glm::vec3 p = dir * t;
          float zSurf;
          surface(p.x, zSurf, slope);
          t = zSurf / dir.z;
        }
        const glm::vec3 p = dir * t;
        const glm::vec4 clip = proj * glm::vec4(p, 1);
        depth[y * kW + x] = 0.5f * (clip.z / clip.w) + 0.5f;
        const glm::vec3 n = glm::normalize(glm::vec3(-slope, 0, 1));  // z = g(x): normal ∝ (−g', 0, 1)
        nm[(y * kW + x) * 4 + 0] = n.x;
        nm[(y * kW + x) * 4 + 1] = n.y;
        nm[(y * kW + x) * 4 + 2] = n.z;
        nm[(y * kW + x) * 4 + 3] = float(material);
      }
    glTextureSubImage2D(t.depth.id(), 0, 0, 0, kW, kH, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
    glTextureSubImage2D(t.normalMaterial.id(), 0, 0, 0, kW, kH, GL_RGBA, GL_FLOAT, nm.data());
  }

  std::vector<float> ao(ShaderLibrary& shaders, const Look& look) {
    runAoPass(shaders, look, proj, view, t);
    std::vector<float> out(kW * kH);
    glGetTextureImage(t.ao.id(), 0, GL_RED, GL_FLOAT, GLsizei(out.size() * sizeof(float)), out.data());
    return out;
  }
};

float centreColumnMean(const std::vector<float>& ao) {
  double s = 0;
  int n = 0;
  for (int y = kH / 4; y < 3 * kH / 4; ++y)
    for (int x = kW / 2 - 2; x <= kW / 2 + 1; ++x) { s += ao[y * kW + x]; ++n; }
  return float(s / n);
}


}  // namespace

using AoGl = test::GlTest;

TEST_F(AoGl, OpenPlaneIsUnoccluded) {
  Synthetic s;
  s.fill([](float, float& z, float& slope) { z = -60.0f; slope = 0.0f; }, ET_MATERIAL_TEETH);
  Look look;
  const auto ao = s.ao(shaders(), look);
  for (float a : ao) ASSERT_NEAR(a, 1.0f, 0.01f);  // no sample rises above the tangent plane
}

TEST_F(AoGl, CreaseIsOccludedAndDarkerWhenNarrower) {
  Look look;
  look.setF(P::ao_radius, 6.0f);
  Synthetic wide, narrow;
  // a concave crease: walls rising towards the camera away from the fold (z = -60 + k|x|)
  wide.fill([](float x, float& z, float& slope) { z = -60.0f + 0.5f * std::abs(x); slope = x >= 0 ? 0.5f : -0.5f; },
            ET_MATERIAL_TEETH);
  narrow.fill([](float x, float& z, float& slope) { z = -60.0f + 2.0f * std::abs(x); slope = x >= 0 ? 2.0f : -2.0f; },
              ET_MATERIAL_TEETH);
  const float aWide = centreColumnMean(wide.ao(shaders(), look));
  const float aNarrow = centreColumnMean(narrow.ao(shaders(), look));
  EXPECT_LT(aWide, 0.9f);
  EXPECT_LT(aNarrow, aWide - 0.1f);
  EXPECT_GT(aNarrow, 0.0f);
}

TEST_F(AoGl, CompositeLeavesSkinBitIdentical) {
  Synthetic s;
  s.fill([](float x, float& z, float& slope) { z = -60.0f + 2.0f * std::abs(x); slope = x >= 0 ? 2.0f : -2.0f; },
         ET_MATERIAL_SKIN);
  Look look;
  s.ao(shaders(), look);
  // linear: arbitrary colours with bits that a multiply by 1.0 in half precision would keep but a real AO would not
  std::vector<float> colour(kW * kH * 4);
  for (size_t i = 0; i < colour.size(); ++i) colour[i] = 0.1f + 0.8f * float((i * 37) % 101) / 101.0f;
  glTextureSubImage2D(s.t.linear.id(), 0, 0, 0, kW, kH, GL_RGBA, GL_FLOAT, colour.data());
  runCompositePass(shaders(), look, s.t);
  std::vector<uint16_t> before(kW * kH * 4), after(kW * kH * 4);
  glGetTextureImage(s.t.linear.id(), 0, GL_RGBA, GL_HALF_FLOAT, GLsizei(before.size() * 2), before.data());
  glGetTextureImage(s.t.composited.id(), 0, GL_RGBA, GL_HALF_FLOAT, GLsizei(after.size() * 2), after.data());
  EXPECT_EQ(before, after);

  // the same crease as teeth is darkened: the mask really switches AO on
  s.fill([](float x, float& z, float& slope) { z = -60.0f + 2.0f * std::abs(x); slope = x >= 0 ? 2.0f : -2.0f; },
         ET_MATERIAL_TEETH);
  s.ao(shaders(), look);
  glTextureSubImage2D(s.t.linear.id(), 0, 0, 0, kW, kH, GL_RGBA, GL_FLOAT, colour.data());
  runCompositePass(shaders(), look, s.t);
  glGetTextureImage(s.t.composited.id(), 0, GL_RGBA, GL_HALF_FLOAT, GLsizei(after.size() * 2), after.data());
  EXPECT_NE(before, after);
}

TEST_F(AoGl, HalfResolutionMatchesFullResolution) {
  // The half-resolution estimate with its depth-aware upsample (ao.resolution = half, the
  // default) against every pixel's own estimate: the same crease darkness within 0.05 (the
  // noise pattern differs, the blur averages it), and an open plane stays unoccluded.
  Look full, half;
  full.setI(P::ao_resolution, 0);
  half.setI(P::ao_resolution, 1);
  for (Look* l : {&full, &half}) l->setF(P::ao_radius, 6.0f);
  Synthetic s;
  s.fill([](float x, float& z, float& slope) { z = -60.0f + 0.5f * std::abs(x); slope = x >= 0 ? 0.5f : -0.5f; },
         ET_MATERIAL_TEETH);
  const float aFull = centreColumnMean(s.ao(shaders(), full));
  const float aHalf = centreColumnMean(s.ao(shaders(), half));
  EXPECT_LT(aFull, 0.9f);
  EXPECT_NEAR(aHalf, aFull, 0.05f);
  Synthetic open;
  open.fill([](float, float& z, float& slope) { z = -60.0f; slope = 0.0f; }, ET_MATERIAL_TEETH);
  for (float a : open.ao(shaders(), half)) ASSERT_NEAR(a, 1.0f, 0.01f);
}

TEST_F(AoGl, TheAoPassesSkipWhatReceivesNoAo) {
  // Skin never receives AO (the composite's mask): the estimate and the blur return 1 for its
  // pixels without marching or filtering (llvmpipe then skips whole blocks of them: on the head
  // at 1280x720, ao 17 -> 5 ms, blur 35 -> 11 ms). The same crease as teeth is occluded.
  for (int resolution : {0, 1}) {
    SCOPED_TRACE(resolution);
    Look look;
    look.setI(P::ao_resolution, resolution);
    Synthetic s;
    auto crease = [](float x, float& z, float& slope) { z = -60.0f + 2.0f * std::abs(x); slope = x >= 0 ? 2.0f : -2.0f; };
    s.fill(crease, ET_MATERIAL_SKIN);
    for (float a : s.ao(shaders(), look)) ASSERT_EQ(a, 1.0f);
    s.fill(crease, ET_MATERIAL_TEETH);
    EXPECT_LT(centreColumnMean(s.ao(shaders(), look)), 0.9f);
  }
}
