// The resolution gate's layout and the widened view (app/editor/resolution_gate.h), and the
// relative slider's fill (app/editor/relative_slider.h).
#include <gtest/gtest.h>

#include <cmath>

#include "app/editor/relative_slider.h"
#include "app/editor/resolution_gate.h"

using namespace eyetooth;
using namespace eyetooth::editor;

namespace {
double halfTan(float fovDeg) { return std::tan(0.5 * double(fovDeg) * 3.14159265358979323846 / 180.0); }
}  // namespace

TEST(ResolutionGate, ANarrowerRenderIsTheMiddleAtFullHeight) {
  const GateLayout g = resolutionGate(2.0f, 1.0f);  // a square render in a 2:1 viewport
  EXPECT_FLOAT_EQ(g.x0, 0.25f);
  EXPECT_FLOAT_EQ(g.x1, 0.75f);
  EXPECT_FLOAT_EQ(g.y0, 0.0f);
  EXPECT_FLOAT_EQ(g.y1, 1.0f);
  EXPECT_FLOAT_EQ(g.fovScale, 1.0f);
  Look look;
  EXPECT_EQ(gatedLook(look, g), look) << "the view is not changed";
}

TEST(ResolutionGate, AWiderRenderWidensTheViewUntilItsWidthFits) {
  const float viewport = 1.25f, render = 16.0f / 9.0f;
  const GateLayout g = resolutionGate(viewport, render);
  EXPECT_FLOAT_EQ(g.x0, 0.0f);
  EXPECT_FLOAT_EQ(g.x1, 1.0f);
  EXPECT_NEAR(g.y1 - g.y0, viewport / render, 1e-6);
  EXPECT_NEAR(g.y0 + g.y1, 1.0f, 1e-6) << "centred";
  Look look;
  look.setF(P::camera_fov, 30.0f);
  const Look wide = gatedLook(look, g);
  // The render's horizontal extent (its aspect x tan(fov/2)) is the viewport's, and the gate's
  // height is the render's vertical extent within the widened view.
  EXPECT_NEAR(halfTan(wide.f(P::camera_fov)) * viewport, halfTan(30.0f) * render, 1e-5);
  EXPECT_NEAR(halfTan(30.0f) / halfTan(wide.f(P::camera_fov)), g.y1 - g.y0, 1e-5);
  EXPECT_EQ(wide.v3(P::camera_position), look.v3(P::camera_position)) << "only the field of view changes";
}

TEST(ResolutionGate, TheSameAspectIsTheWholeViewport) {
  const GateLayout g = resolutionGate(1.5f, 1.5f);
  EXPECT_FLOAT_EQ(g.x0, 0.0f);
  EXPECT_FLOAT_EQ(g.x1, 1.0f);
  EXPECT_FLOAT_EQ(g.fovScale, 1.0f);
  const GateLayout bad = resolutionGate(0.0f, NAN);
  EXPECT_FLOAT_EQ(bad.fovScale, 1.0f) << "a zero-sized viewport gives no gate, never NaN";
}

TEST(RelativeSlider, FillFollowsTheDragScale) {
  EXPECT_FLOAT_EQ(sliderFraction(0.0f, -10.0f, 10.0f, false), 0.5f);
  EXPECT_FLOAT_EQ(sliderFraction(-20.0f, -10.0f, 10.0f, false), 0.0f);
  EXPECT_FLOAT_EQ(sliderFraction(10.0f, 1.0f, 10000.0f, true), 0.25f) << "log: a decade of four";
  EXPECT_FLOAT_EQ(sliderFraction(0.0f, 0.0f, 1000.0f, true), 0.0f);
  EXPECT_FLOAT_EQ(sliderFraction(NAN, 0.0f, 1.0f, false), 0.0f);
}
