// The editor's frame log (app/editor/frame_log.h): marks, percentiles, freezes, the longest frames.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "app/editor/frame_log.h"

using eyetooth::editor::FrameLog;

TEST(FrameLog, SummarisesEachMarkAndCountsFreezes) {
  FrameLog log;
  log.record(10.0);  // under "start"
  log.mark("drag");
  for (int i = 1; i <= 20; ++i) log.record(double(i));  // 1..20 ms: p95 (nearest rank) = 19
  log.mark("environment");
  log.record(150.0);
  log.record(100.0);  // exactly the limit: not a freeze
  log.mark("drag");   // a repeated mark adds to the first
  log.record(30.0);
  EXPECT_EQ(log.frames(), 24u);
  EXPECT_DOUBLE_EQ(log.maxMs(), 150.0);

  const auto j = nlohmann::json::parse(log.toJson());
  EXPECT_EQ(j["frames"], 24);
  EXPECT_EQ(j["freeze_ms"], 100.0);
  ASSERT_EQ(j["marks"].size(), 3u);
  EXPECT_EQ(j["marks"][0]["mark"], "start");
  EXPECT_EQ(j["marks"][1]["mark"], "drag");
  EXPECT_EQ(j["marks"][1]["frames"], 21);
  EXPECT_EQ(j["marks"][1]["max_ms"], 30.0);
  EXPECT_EQ(j["marks"][1]["p95_ms"], 20.0);  // 21 frames: rank ceil(19.95) = 20 -> the 20th smallest, 20 ms
  EXPECT_EQ(j["marks"][1]["over_freeze"], 0);
  EXPECT_EQ(j["marks"][2]["mark"], "environment");
  EXPECT_EQ(j["marks"][2]["over_freeze"], 1);
  EXPECT_EQ(j["marks"][2]["mean_ms"], 125.0);
  ASSERT_EQ(j["longest"].size(), FrameLog::kLongest);
  EXPECT_EQ(j["longest"][0]["ms"], 150.0);
  EXPECT_EQ(j["longest"][0]["mark"], "environment");
  EXPECT_EQ(j["longest"][0]["frame"], 21);
  EXPECT_EQ(j["longest"][1]["ms"], 100.0);
  EXPECT_EQ(j["longest"][2]["ms"], 30.0);
  EXPECT_EQ(j["longest"][2]["mark"], "drag");
}

TEST(FrameLog, AnEmptyLogIsValidJson) {
  const auto j = nlohmann::json::parse(FrameLog().toJson());
  EXPECT_EQ(j["frames"], 0);
  EXPECT_TRUE(j["marks"].empty());
  EXPECT_TRUE(j["longest"].empty());
}

// The frames that drew an interaction frame (a drag's moving frames) summarised apart: the
// 30 fps target is about them, not the press, the release and the refined frame after.
TEST(FrameLog, MovingFramesAreSummarisedApart) {
  FrameLog log;
  log.mark("orbit");
  log.record(5.0);  // the press
  for (int i = 1; i <= 10; ++i) log.record(20.0 + double(i), true);  // 21..30 ms: p95 = 30
  log.record(90.0);  // the refined frame's first step at rest
  log.mark("idle");
  log.record(4.0);
  const auto j = nlohmann::json::parse(log.toJson());
  ASSERT_EQ(j["marks"].size(), 2u);
  const auto& orbit = j["marks"][0];
  EXPECT_EQ(orbit["frames"], 12);
  EXPECT_EQ(orbit["moving_frames"], 10);
  EXPECT_EQ(orbit["moving_mean_ms"], 25.5);
  EXPECT_EQ(orbit["moving_p95_ms"], 30.0);
  EXPECT_EQ(orbit["max_ms"], 90.0);
  EXPECT_FALSE(j["marks"][1].contains("moving_frames")) << "a mark without moving frames has none";
}
