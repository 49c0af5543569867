// The eye on the GPU: corneal refraction against the CPU ray trace, and golden images.
#include <gtest/gtest.h>

#include "render/core/camera.h"
#include "render/core/eye_model.h"
#include "render/core/params.h"
#include "render/core/preset.h"
#include "tests/gl_test.h"
#include "tests/golden.h"

using namespace eyetooth;

namespace {

Look eyeLook() {
  Look look;
  EXPECT_EQ(applyOverride("scene.model=eyes", look), "");
  EXPECT_EQ(applyOverride("post.tonemap=none", look), "");
  look.setI(P::eye_texture_size, 256);  // small textures keep the test fast; geometry does not depend on them
  return look;
}

}  // namespace

struct RefractionCase {
  const char* name;
  float azimuthDeg, elevationDeg;  // camera direction around the subject's right eye
};
void PrintTo(const RefractionCase& c, std::ostream* os) { *os << c.name; }

class RefractionGl : public test::GlTest, public ::testing::WithParamInterface<RefractionCase> {};

// Each pixel where the GPU saw the cornea reports the iris-plane point its refracted
// view ray reaches (shading.debug_view = iris_hit); the CPU traces the same pixel ray
// in double precision. The issue asks for 0.05 mm; the GPU re-intersects the analytic
// cornea in float, so the error is ~1e-3 mm plus RGBA16F storage (2^-8 mm at 4–8 mm).
TEST_P(RefractionGl, IrisHitMatchesCpuRayTrace) {
  const RefractionCase& c = GetParam();
  Look look = eyeLook();
  look.setI(P::shading_debug_view, 4);  // iris_hit
  const float halfIpd = 0.5f * look.f(P::eye_interpupillary_distance);
  const glm::vec3 eyeCentre(-halfIpd, 0, 0);  // the subject's right eye
  const float az = glm::radians(c.azimuthDeg), el = glm::radians(c.elevationDeg);
  const glm::vec3 dir(std::sin(az) * std::cos(el), std::sin(el), std::cos(az) * std::cos(el));
  look.setV3(P::camera_position, eyeCentre + dir * 45.0f);
  look.setV3(P::camera_target, eyeCentre + glm::vec3(0, 0, 8));
  look.setF(P::camera_fov, 20.0f);
  const int n = 96;
  Renderer r(shaders());
  r.render(look, n, n);
  const Image gpu = r.readLinear(look);

  const EyeGeometry g = EyeGeometry::fromLook(look);
  const Camera cam = Camera::fromLook(look);
  int compared = 0, cpuHits = 0;
  double worst = 0;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      glm::dvec3 o, d;
      cam.primaryRay(x + 0.5, y + 0.5, n, n, o, d);
      auto hit = traceToIris(g, look.f(P::cornea_ior), o - glm::dvec3(eyeCentre), d);
      const float* px = gpu.at(x, y);
      const bool gpuHit = std::abs(px[2] - 1.0f) < 1e-3f;
      if (!hit) continue;
      ++cpuHits;
      if (!gpuHit) continue;  // a pixel at the limbus can be covered by the sclera part of the mesh
      ++compared;
      const double err = glm::length(glm::dvec2(px[0], px[1]) - glm::dvec2(hit->irisPoint));
      worst = std::max(worst, err);
      EXPECT_LT(err, 0.05) << "pixel " << x << "," << y << " GPU (" << px[0] << ", " << px[1] << ") CPU ("
                           << hit->irisPoint.x << ", " << hit->irisPoint.y << ")";
    }
  EXPECT_GT(compared, 200) << "too few cornea pixels to test";
  EXPECT_GT(compared, cpuHits * 0.9) << "the GPU missed cornea pixels the CPU hit";
  RecordProperty("worst_error_mm", std::to_string(worst));
}

INSTANTIATE_TEST_SUITE_P(ViewDirections, RefractionGl,
                         ::testing::Values(RefractionCase{"frontal", 0, 0}, RefractionCase{"side_30", 30, 0},
                                           RefractionCase{"up_down_25", -10, -25},
                                           RefractionCase{"grazing_60", 60, 5},
                                           RefractionCase{"grazing_72", -72, 0}),
                         [](const ::testing::TestParamInfo<RefractionCase>& i) { return std::string(i.param.name); });

using EyeGl = test::GlTest;

TEST_F(EyeGl, GoldenUnderPointLight) {
  auto res = test::renderAndCompareGolden(shaders(), "eye-point-light", 128, 96);
  EXPECT_TRUE(res.pass) << res.summary();
}

// Also covers the GPU prefilter of the procedural studio, whose sums round differently across CPUs.
TEST_F(EyeGl, GoldenUnderTheStudioEnvironment) {
  auto res = test::renderAndCompareGolden(shaders(), "eye-environment", 128, 96);
  EXPECT_TRUE(res.pass) << res.summary();
}

TEST_F(EyeGl, PupilFollowsTheLight) {
  Look look = eyeLook();
  Renderer r(shaders());
  look.setF(P::light0_intensity, 100.0f);
  r.updatePupil(look, -1);
  const double bright = r.pupilDiameterMm();
  look.setF(P::light0_intensity, 0.001f);
  r.updatePupil(look, -1);
  const double dark = r.pupilDiameterMm();
  EXPECT_LT(bright, dark);
  EXPECT_GE(bright, 1.5);
  EXPECT_LE(dark, 8.5);
  // dilation is animated, not instant
  look.setF(P::light0_intensity, 100.0f);
  r.updatePupil(look, -1);
  look.setF(P::light0_intensity, 0.001f);
  r.updatePupil(look, 0.1);
  EXPECT_LT(r.pupilDiameterMm(), dark - 0.5);
  EXPECT_GT(r.pupilDiameterMm(), bright);
}
