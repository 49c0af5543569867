// Curve control-point editing (app/editor/curve_edit.h): the invariants the
// widget relies on, checked without a window.
#include <gtest/gtest.h>

#include <cmath>

#include "app/editor/curve_edit.h"

using namespace eyetooth;
using namespace eyetooth::editor;

namespace {
void expectValid(const Curve& c) {
  ASSERT_GE(int(c.size()), kCurveMinPoints);
  ASSERT_LE(int(c.size()), kCurveMaxPoints);
  for (size_t i = 0; i < c.size(); ++i) {
    EXPECT_GE(c[i].x, 0.0f);
    EXPECT_LE(c[i].x, 1.0f);
    EXPECT_GE(c[i].y, 0.0f);
    EXPECT_LE(c[i].y, 1.0f);
    if (i > 0) {
      EXPECT_GE(c[i].x - c[i - 1].x, kCurveMinGap * 0.999f) << "at " << i;
    }
  }
}
}  // namespace

TEST(CurveEdit, InsertKeepsXSortedAndReturnsTheIndex) {
  Curve c{{0, 0}, {1, 1}};
  EXPECT_EQ(curveInsert(c, {0.5f, 0.2f}), 1);
  EXPECT_EQ(curveInsert(c, {0.25f, 0.9f}), 1);
  EXPECT_EQ(curveInsert(c, {0.75f, 0.4f}), 3);
  ASSERT_EQ(c.size(), 5u);
  EXPECT_EQ(c[1], glm::vec2(0.25f, 0.9f));
  EXPECT_EQ(c[2], glm::vec2(0.5f, 0.2f));
  expectValid(c);
}

TEST(CurveEdit, InsertClampsToTheUnitSquareAndRefusesDuplicatesAndOverflow) {
  Curve c{{0.1f, 0}, {0.9f, 1}};
  EXPECT_EQ(curveInsert(c, {2.0f, -1.0f}), 2);
  EXPECT_EQ(c[2], glm::vec2(1.0f, 0.0f));
  EXPECT_EQ(curveInsert(c, {0.1f + kCurveMinGap * 0.5f, 0.5f}), -1) << "too close to an existing x";
  EXPECT_EQ(curveInsert(c, {std::nanf(""), 0.5f}), 0) << "NaN becomes 0";
  Curve full;
  for (int i = 0; i < kCurveMaxPoints; ++i) full.push_back({i / float(kCurveMaxPoints), 0.5f});
  EXPECT_EQ(curveInsert(full, {0.999f, 0.5f}), -1);
  EXPECT_EQ(int(full.size()), kCurveMaxPoints);
}

TEST(CurveEdit, MoveStaysBetweenNeighboursAndInsideTheSquare) {
  Curve c{{0, 0}, {0.5f, 0.5f}, {1, 1}};
  EXPECT_EQ(curveMove(c, 1, {0.9f, 2.0f}), 1);
  EXPECT_FLOAT_EQ(c[1].x, 0.9f);
  EXPECT_FLOAT_EQ(c[1].y, 1.0f);
  curveMove(c, 1, {1.5f, 0.3f});  // past the right neighbour: stops short of it
  EXPECT_FLOAT_EQ(c[1].x, 1.0f - kCurveMinGap);
  curveMove(c, 1, {-3.0f, 0.3f});
  EXPECT_FLOAT_EQ(c[1].x, kCurveMinGap);
  curveMove(c, 0, {0.7f, 0.1f});  // the first point cannot pass the second
  EXPECT_LE(c[0].x, c[1].x - kCurveMinGap * 0.999f);
  EXPECT_EQ(curveMove(c, 7, {0, 0}), -1);
  expectValid(c);
}

TEST(CurveEdit, DeleteKeepsAtLeastTwoPoints) {
  Curve c{{0, 0}, {0.5f, 0.5f}, {1, 1}};
  EXPECT_TRUE(curveDelete(c, 1));
  EXPECT_FALSE(curveDelete(c, 0));
  EXPECT_FALSE(curveDelete(c, 5));
  EXPECT_EQ(c.size(), 2u);
}

TEST(CurveEdit, HitFindsTheNearestPointWithinThePixelRadius) {
  const Curve c{{0, 0}, {0.5f, 0.5f}, {0.52f, 0.5f}, {1, 1}};
  const glm::vec2 px(200.0f, 100.0f);  // a 200x100-pixel widget
  EXPECT_EQ(curveHit(c, {0.515f, 0.5f}, px, 8.0f), 2);
  EXPECT_EQ(curveHit(c, {0.25f, 0.9f}, px, 8.0f), -1);
}

TEST(CurveEdit, SanitizeRepairsAnyInput) {
  Curve c{{0.8f, 2.0f}, {0.2f, -1.0f}, {0.2f, 0.5f}, {std::nanf(""), 0.3f}};
  curveSanitize(c);
  expectValid(c);
  EXPECT_EQ(c.front(), glm::vec2(0.0f, 0.3f));
  Curve one{{0.3f, 0.7f}};
  curveSanitize(one);
  expectValid(one);
  EXPECT_FLOAT_EQ(evalCurve(one, 0.5f), 0.7f);
  Curve none;
  curveSanitize(none);
  expectValid(none);
}

TEST(CurveEdit, EditedCurvesStayValidParameterValues) {
  // Whatever the widget does, the result must pass the table's own validation.
  Curve c{{0, 1}, {1, 0.35f}};
  for (int i = 0; i < 100; ++i) curveInsert(c, {(i * 37 % 101) / 100.0f, (i * 53 % 97) / 96.0f});
  for (int i = 0; i < int(c.size()); i += 3) curveMove(c, i, {c[i].x + 0.3f, c[i].y - 0.4f});
  expectValid(c);
  const auto& table = paramTable();
  for (int i = 0; i < int(table.size()); ++i) {
    if (table[i].type != ParamType::Curve) continue;
    ParamValue v = table[i].def;
    v.curve = c;
    EXPECT_EQ(validateParamValue(P(i), v), "") << table[i].name;
  }
}
