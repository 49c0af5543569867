// The editor's interaction frame (render/core/interaction.h): its look and its adaptive size.
#include <gtest/gtest.h>

#include <cmath>

#include "render/core/interaction.h"
#include "render/core/params.h"

namespace eyetooth {
namespace {

TEST(Interaction, LookOnlyDropsAnisotropicFilteringShadowTapsAndSkinsShadowMask) {
  Look look;
  look.setF(P::post_exposure, 1.5f);
  ASSERT_GT(look.i(P::shading_texture_anisotropy), 1);
  const Look moving = interactionLook(look);
  ASSERT_EQ(look.i(P::shadow_quality), 0);          // full
  ASSERT_EQ(look.i(P::shadow_skin_resolution), 1);  // half: the mask
  EXPECT_EQ(moving.i(P::shading_texture_anisotropy), 1);
  EXPECT_EQ(moving.i(P::shadow_quality), 1);          // fast
  EXPECT_EQ(moving.i(P::shadow_skin_resolution), 0);  // full: per pixel
  EXPECT_NE(moving, look);
  Look same = moving;
  same.setI(P::shading_texture_anisotropy, look.i(P::shading_texture_anisotropy));
  same.setI(P::shadow_quality, look.i(P::shadow_quality));
  same.setI(P::shadow_skin_resolution, look.i(P::shadow_skin_resolution));
  EXPECT_EQ(same, look) << "the interaction look changed more than the texture and shadow filtering";
  EXPECT_EQ(interactionLook(moving), moving);
}

TEST(Interaction, StartsAtHalfSizeAndNeverBelowOnePixel) {
  const InteractionScale s;
  EXPECT_EQ(s.divisor(), 2);
  const InteractionFrame f = s.frame(1280, 720);
  EXPECT_EQ(f.width, 640);
  EXPECT_EQ(f.height, 360);
  EXPECT_EQ(f.divisor, 2);
  const InteractionFrame tiny = s.frame(1, 3);
  EXPECT_EQ(tiny.width, 1);
  EXPECT_EQ(tiny.height, 1);
}

TEST(Interaction, SlowFramesCoarsenOneStepAtATimeDownToTheLimit) {
  InteractionScale s;
  s.record(300.0);  // a software-GL frame: far over the 33 ms budget
  EXPECT_EQ(s.divisor(), 3);
  s.record(300.0);
  EXPECT_EQ(s.divisor(), 4) << "one step per frame";
  for (int i = 0; i < kInteractionMaxDivisor; ++i) s.record(300.0);
  EXPECT_EQ(s.divisor(), kInteractionMaxDivisor);
  s.record(300.0);
  EXPECT_EQ(s.divisor(), kInteractionMaxDivisor) << "never coarser than the limit";
  EXPECT_EQ(s.frame(1280, 720).width, 1280 / kInteractionMaxDivisor);
}

TEST(Interaction, FastFramesRefineOnlyWhenTheFinerFrameFitsTheBudget) {
  InteractionScale s;
  s.record(300.0);
  s.record(300.0);
  ASSERT_EQ(s.divisor(), 4);  // 2 -> 3 -> 4
  // At divisor 4, divisor 3 has (4/3)^2 = 1.78x the pixels: 15 ms -> ~27 ms, over 70 % of 33 ms.
  s.record(15.0);
  EXPECT_EQ(s.divisor(), 4);
  s.record(10.0);  // -> ~17.8 ms: fits
  EXPECT_EQ(s.divisor(), 3);
  s.record(1.0);  // a GPU: refine to full size, one step per frame
  EXPECT_EQ(s.divisor(), 2);
  s.record(1.0);
  EXPECT_EQ(s.divisor(), 1);
  s.record(1.0);
  EXPECT_EQ(s.divisor(), kInteractionMinDivisor);
  EXPECT_EQ(s.frame(1280, 720).width, 1280);
}

TEST(Interaction, SettleJumpsToTheDivisorTheMeasuredFramePredicts) {
  InteractionScale s;
  // 150 ms at divisor 2: divisor d takes 150 (2/d)^2 ms; 33.3 ms needs d >= 2 sqrt(4.5) = 4.24.
  s.settle(150.0, 2);
  EXPECT_EQ(s.divisor(), 5);
  EXPECT_EQ(s.frame(1280, 720).width, 256);
  // A frame on budget at divisor 3 stays at 3; a GPU's 1 ms frame at 4 goes to full size.
  s.settle(kInteractionBudgetMs, 3);
  EXPECT_EQ(s.divisor(), 3);
  s.settle(1.0, 4);
  EXPECT_EQ(s.divisor(), kInteractionMinDivisor);
  // A frame that includes a shader compile's second: the coarsest divisor, not beyond.
  s.settle(2000.0, 2);
  EXPECT_EQ(s.divisor(), kInteractionMaxDivisor);
  s.settle(std::nan(""), 2);
  s.settle(-1.0, 2);
  s.settle(10.0, 0);
  EXPECT_EQ(s.divisor(), kInteractionMaxDivisor) << "not a measurement: unchanged";
}

// The rest of the UI frame (the window's drawing) counts against the budget but does not scale
// with the pixels: it never keeps a fast render from refining, and the two add up to a miss.
TEST(Interaction, TheUiFramesOtherWorkCountsButDoesNotScale) {
  InteractionScale s;
  s.record(20.0, 20.0);  // 40 ms of window: a miss although the render alone fits
  EXPECT_EQ(s.divisor(), 3);
  // At divisor 3 a render of 8 ms predicts 8 (3/2)^2 = 18 ms at 2; with 4 ms of drawing 22 ms,
  // within 70 % of the budget (23.3): finer. Scaled as pixels, 12 ms × 2.25 = 27 would not be.
  s.record(8.0, 4.0);
  EXPECT_EQ(s.divisor(), 2);
  // A GPU: 1 ms renders under 8 ms of drawing refine to full size (8 + 4 = 12 ms at divisor 1),
  // as a window's fixed cost scaled with the pixels (9 ms × 4 = 36 ms) never would.
  s.record(1.0, 8.0);
  EXPECT_EQ(s.divisor(), 1);
  s.record(1.0, std::nan(""));  // not a time: as 0
  s.record(1.0, -5.0);
  EXPECT_EQ(s.divisor(), 1);
  s.record(std::nan(""), 50.0);  // no render time: not a measurement
  EXPECT_EQ(s.divisor(), 1);
}

TEST(Interaction, WithinTheBudgetButNoRoomToRefineStays) {
  InteractionScale s;
  s.record(kInteractionBudgetMs);  // exactly on budget: not a miss
  EXPECT_EQ(s.divisor(), 2);
  s.record(std::nan(""));  // not a measurement
  s.record(-1.0);
  EXPECT_EQ(s.divisor(), 2);
}


// equalCostBands: the refined frame's bands, cut where the last frame's cost accumulates evenly.
TEST(Interaction, BandsOfEqualCostFollowTheMeasuredCostPerRow) {
  // No measurement, or one that does not fit: equal rows.
  EXPECT_EQ(equalCostBands({}, {}, 100, 4), (std::vector<int>{0, 25, 50, 75, 100}));
  EXPECT_EQ(equalCostBands({0, 50, 90}, {1.0, 1.0}, 100, 2), (std::vector<int>{0, 50, 100})) << "rows end short";
  EXPECT_EQ(equalCostBands({0, 50, 100}, {1.0}, 100, 2), (std::vector<int>{0, 50, 100})) << "one time for two bands";
  EXPECT_EQ(equalCostBands({0, 50, 100}, {0.0, 0.0}, 100, 2), (std::vector<int>{0, 50, 100})) << "no time";
  EXPECT_EQ(equalCostBands({0, 50, 100}, {NAN, 1.0}, 100, 2), (std::vector<int>{0, 50, 100}));
  EXPECT_EQ(equalCostBands({0, 60, 60, 100}, {1.0, 1.0, 1.0}, 100, 2), (std::vector<int>{0, 50, 100})) << "empty band";
  // Uniform cost: equal rows again.
  EXPECT_EQ(equalCostBands({0, 50, 100}, {10.0, 10.0}, 100, 4), (std::vector<int>{0, 25, 50, 75, 100}));
  // The top half costs 3x the bottom per row (the eyes): of 4 bands the top half gets 3, the
  // bottom one band of 50 rows (1 % floor aside: 48.5).
  const std::vector<int> b = equalCostBands({0, 50, 100}, {10.0, 30.0}, 100, 4);
  ASSERT_EQ(b.size(), 5u);
  EXPECT_EQ(b.front(), 0);
  EXPECT_EQ(b.back(), 100);
  EXPECT_NEAR(b[1], 50, 2);
  EXPECT_NEAR(b[2], 67, 2);
  EXPECT_NEAR(b[3], 83, 2);
  // One dear row among cheap ones: it gets a band of its own, and every band keeps a row.
  const std::vector<int> c = equalCostBands({0, 10, 11, 20}, {0.0, 100.0, 0.0}, 20, 3);
  ASSERT_EQ(c.size(), 4u);
  for (size_t i = 1; i < c.size(); ++i) EXPECT_GT(c[i], c[i - 1]) << "band " << i - 1 << " has no row";
  EXPECT_LE(c[1], 10);
  EXPECT_GE(c[2], 11);
  // A measurement with all the cost in the bottom rows (another scene): the top band would take
  // nearly every row, but none takes more than twice the equal rows.
  const std::vector<int> d = equalCostBands({0, 10, 100}, {100.0, 0.0}, 100, 5);
  ASSERT_EQ(d.size(), 6u);
  EXPECT_EQ(d.back(), 100);
  for (size_t i = 1; i < d.size(); ++i) {
    EXPECT_GT(d[i], d[i - 1]);
    EXPECT_LE(d[i] - d[i - 1], 40) << "band " << i - 1;
  }
  // More bands than rows: one row each.
  EXPECT_EQ(equalCostBands({0, 3}, {5.0}, 3, 8), (std::vector<int>{0, 1, 2, 3}));
}

}  // namespace
}  // namespace eyetooth
