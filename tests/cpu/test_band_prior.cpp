// The refined frame's band prior (render/core/band_prior.h): where the parts project, weighted.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "render/core/band_prior.h"
#include "render/core/interaction.h"

namespace eyetooth {
namespace {

// An orthographic view of x, y in -1..1 onto a 100 × 100 frame: pixel = (ndc + 1) × 50.
const glm::mat4 kOrtho = glm::ortho(-1.0f, 1.0f, -1.0f, 1.0f, -10.0f, 10.0f);

BandPriorPart box(glm::vec3 lo, glm::vec3 hi, float weight) {
  BandPriorPart p;
  p.lo = lo;
  p.hi = hi;
  p.weight = weight;
  return p;
}

TEST(BandPrior, EachPartAddsItsWeightTimesItsWidthToTheRowsItSpans) {
  // A box over x -0.5..0.5 (50 px wide), y 0..0.5 (rows 50..75), weight 2.
  const std::vector<double> rows = bandPriorRowCosts({box({-0.5f, 0.0f, 0.0f}, {0.5f, 0.5f, 0.0f}, 2.0f)}, kOrtho, 100, 100);
  ASSERT_EQ(rows.size(), 100u);
  EXPECT_DOUBLE_EQ(rows[49], 0.0);
  EXPECT_DOUBLE_EQ(rows[50], 100.0);
  EXPECT_DOUBLE_EQ(rows[74], 100.0);
  EXPECT_DOUBLE_EQ(rows[75], 0.0);
  // A second part adds; one moved by its model matrix lands where it is moved to.
  BandPriorPart moved = box({-0.1f, -0.1f, 0.0f}, {0.1f, 0.1f, 0.0f}, 1.0f);
  moved.model = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, -0.8f, 0.0f));  // y -0.9..-0.7: rows 5..15
  const std::vector<double> two =
      bandPriorRowCosts({box({-0.5f, 0.0f, 0.0f}, {0.5f, 0.5f, 0.0f}, 2.0f), moved}, kOrtho, 100, 100);
  EXPECT_NEAR(two[10], 10.0, 1e-4);  // 10 px wide
  EXPECT_NEAR(two[4], 0.0, 1e-4);
  EXPECT_NEAR(two[60], 100.0, 1e-4);
}

TEST(BandPrior, PartlyCoveredRowsOffScreenAndBehindTheCamera) {
  // y 0.01..0.03: rows 50.5..51.5, half of row 50 and half of row 51.
  const std::vector<double> half = bandPriorRowCosts({box({-1.0f, 0.01f, 0.0f}, {1.0f, 0.03f, 0.0f}, 1.0f)}, kOrtho, 100, 100);
  EXPECT_NEAR(half[50], 50.0, 1e-3);
  EXPECT_NEAR(half[51], 50.0, 1e-3);
  // Off the frame, empty or weightless boxes: nothing.
  const std::vector<double> none = bandPriorRowCosts({box({2.0f, 2.0f, 0.0f}, {3.0f, 3.0f, 0.0f}, 1.0f),
                                                      box({1.0f, 1.0f, 1.0f}, {0.0f, 0.0f, 0.0f}, 1.0f),
                                                      box({-1.0f, -1.0f, 0.0f}, {1.0f, 1.0f, 0.0f}, 0.0f)},
                                                     kOrtho, 100, 100);
  ASSERT_EQ(none.size(), 100u);
  for (double r : none) EXPECT_EQ(r, 0.0);
  // A box around a perspective camera (corners behind it): the whole frame.
  const glm::mat4 persp = glm::perspective(glm::radians(60.0f), 1.0f, 0.1f, 100.0f);
  const std::vector<double> around = bandPriorRowCosts({box(glm::vec3(-1.0f), glm::vec3(1.0f), 1.0f)}, persp, 100, 80);
  ASSERT_EQ(around.size(), 80u);
  for (double r : around) EXPECT_DOUBLE_EQ(r, 100.0);
  // Wholly behind it (z 1..3 while the camera looks down -z): nothing.
  const std::vector<double> behind =
      bandPriorRowCosts({box(glm::vec3(-1.0f, -1.0f, 1.0f), glm::vec3(1.0f, 1.0f, 3.0f), 1.0f)}, persp, 100, 80);
  ASSERT_EQ(behind.size(), 80u);
  for (double r : behind) EXPECT_EQ(r, 0.0);
  EXPECT_TRUE(bandPriorRowCosts({}, kOrtho, 0, 10).empty());
}

// What the renderer does with it: bands of about equal prior cost, narrow over a dear part.
TEST(BandPrior, CutsNarrowBandsOverADearPart) {
  // Skin over the whole frame (weight 1), an eye over rows 40..50 (weight 6, 40 px wide).
  const std::vector<double> cost = bandPriorRowCosts(
      {box({-1.0f, -1.0f, 0.0f}, {1.0f, 1.0f, 0.0f}, 1.0f), box({-0.4f, -0.2f, 0.0f}, {0.4f, 0.0f, 0.0f}, 6.0f)}, kOrtho,
      100, 100);
  std::vector<int> rows(101);
  for (int r = 0; r <= 100; ++r) rows[size_t(r)] = r;
  const std::vector<int> bands = equalCostBands(rows, cost, 100, 6);
  ASSERT_EQ(bands.size(), 7u);
  int narrowest = 100, at = -1;
  for (size_t b = 0; b + 1 < bands.size(); ++b)
    if (bands[b + 1] - bands[b] < narrowest) {
      narrowest = bands[b + 1] - bands[b];
      at = int(b);
    }
  EXPECT_LT(narrowest, 100 / 6) << "equal rows";
  EXPECT_GE(bands[size_t(at) + 1], 41) << "the narrowest band is not over the eye";
  EXPECT_LE(bands[size_t(at)], 49) << "the narrowest band is not over the eye";
}

}  // namespace
}  // namespace eyetooth
