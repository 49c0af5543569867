// The fitted eyes of the shipped head on the GPU: the iris darkening curve reaches exactly
// the pixels the material AOV calls iris (the cornea's refracted view of the iris, filtered at
// the limbus), and the fit's limbus, not the look's eye.limbus_radius, bounds them.
#include <gtest/gtest.h>

#include "render/core/framing.h"
#include "render/core/params.h"
#include "render/core/preset.h"
#include "render/core/scene_parts.h"
#include "tests/gl_test.h"

using namespace eyetooth;

class HeadEyesGl : public test::GlTest {};

namespace {

Look eyeCloseUp() {
  Look look;  // the default head
  look.setI(P::eye_texture_size, 256);
  look.setI(P::post_tonemap, 0);
  SceneBuilder b;
  EXPECT_EQ(applyView(b.build(look), "eye_right", 1.0f, look), "");
  return look;
}

int countMaterial(const Image& mat, int id) {
  int n = 0;
  for (int y = 0; y < mat.height; ++y)
    for (int x = 0; x < mat.width; ++x) n += int(mat.at(x, y)[0] + 0.5f) == id;
  return n;
}

}  // namespace

TEST_F(HeadEyesGl, TheDarkeningCurveChangesOnlyIrisPixels) {
  const int n = 160;
  Look a = eyeCloseUp();
  Renderer r(shaders());
  r.render(a, n, n);
  const Image linA = r.readLinear(a), matA = r.readAov(Aov::MaterialId, a);
  Look b = a;
  ASSERT_EQ(applyOverride("iris.darkening=0 0.3; 0.5 0.6; 1 0.1", b), "");
  r.render(b, n, n);
  const Image linB = r.readLinear(b), matB = r.readAov(Aov::MaterialId, b);
  int iris = 0, irisChanged = 0, otherChanged = 0;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const int m = int(matA.at(x, y)[0] + 0.5f);
      ASSERT_EQ(m, int(matB.at(x, y)[0] + 0.5f)) << "the material AOV moved at " << x << "," << y;
      const float* p = linA.at(x, y);
      const float* q = linB.at(x, y);
      const bool same = p[0] == q[0] && p[1] == q[1] && p[2] == q[2];
      if (m == ET_MATERIAL_IRIS) ++iris, irisChanged += !same;
      else if (!same) {
        ++otherChanged;
        ADD_FAILURE_AT(__FILE__, __LINE__) << "pixel " << x << "," << y << " (material " << m << ") changed";
        if (otherChanged > 5) return;
      }
    }
  EXPECT_GT(iris, 300) << "the iris should fill a good part of the close-up";
  // The pupil is iris material too (the AOV marks where the refracted ray lands inside the limbus)
  // but has no darkening: 86 % of the iris pixels change at this size.
  EXPECT_GT(irisChanged, iris * 3 / 4) << "the curve should reach the iris pixels outside the pupil";
}

// eye.limbus_radius shapes generated eyes only: a loaded eye's limbus is the fit's, unless
// eye.fit = sphere hands the geometry back to the parameters.
TEST_F(HeadEyesGl, LoadedEyesTakeTheirLimbusFromTheFit) {
  const int n = 128;
  Look a = eyeCloseUp();
  Renderer r(shaders());
  r.render(a, n, n);
  const int irisA = countMaterial(r.readAov(Aov::MaterialId, a), ET_MATERIAL_IRIS);
  Look b = a;
  b.setF(P::eye_limbus_radius, 4.5f);
  r.render(b, n, n);
  const int irisB = countMaterial(r.readAov(Aov::MaterialId, b), ET_MATERIAL_IRIS);
  EXPECT_EQ(irisA, irisB);
  b.setI(P::eye_fit, 1);  // sphere: the parameters' limbus, 4.5 mm against the fit's 5.4
  r.render(b, n, n);
  const int irisC = countMaterial(r.readAov(Aov::MaterialId, b), ET_MATERIAL_IRIS);
  EXPECT_LT(irisC, irisA * 9 / 10);
  EXPECT_GT(irisC, 0);
}
