// The memory estimate and limit (#15 item 1): jobs that cannot fit are refused before
// anything is allocated, with a message naming the size, the estimate and the limit.
#include <gtest/gtest.h>
#include <stdlib.h>

#include "app/export/turntable_exporter.h"
#include "render/core/memory_budget.h"

using namespace eyetooth;

TEST(MemoryBudget, EstimateCountsTargetsAndFramesInFlight) {
  const MemoryEstimate still = estimateFrameMemory(1280, 720, 0, 0, 1);
  EXPECT_EQ(still.targetBytes, size_t(1280) * 720 * kTargetBytesPerPixel);
  EXPECT_EQ(still.framesBytes, size_t(1280) * 720 * (kRawBytesPerPixel + kConvertedBytesPerPixel));
  const MemoryEstimate ring = estimateFrameMemory(100, 100, 2, 1, 2);
  EXPECT_EQ(ring.framesBytes, size_t(10000) * (4 * kRawBytesPerPixel + kRawBytesPerPixel +
                                               2 * (kRawBytesPerPixel + kConvertedBytesPerPixel)));
}

TEST(MemoryBudget, LimitParsesSizesAndPercentages) {
  size_t b = 0;
  EXPECT_EQ(memoryLimitBytes("8G", b), "");
  EXPECT_EQ(b, size_t(8) << 30);
  EXPECT_EQ(memoryLimitBytes("512M", b), "");
  EXPECT_EQ(b, size_t(512) << 20);
  EXPECT_EQ(memoryLimitBytes("1.5K", b), "");
  EXPECT_EQ(b, size_t(1536));
  if (physicalMemoryBytes() > 0) {
    EXPECT_EQ(memoryLimitBytes("50%", b), "");
    EXPECT_NEAR(double(b), physicalMemoryBytes() / 2.0, 1.0);
  }
  for (const char* badValue : {"", "abc", "0", "-1G", "8Q", "1e30G", "150%"}) {
    const std::string e = memoryLimitBytes(badValue, b);
    if (std::string(badValue).empty()) continue;  // "": the default, not an error
    EXPECT_NE(e.find(std::string("'") + badValue + "'"), std::string::npos) << badValue << ": " << e;
  }
}

TEST(MemoryBudget, EnvironmentOverridesTheDefault) {
  size_t b = 0;
  setenv("EYETOOTH_MEMORY_LIMIT", "3G", 1);
  EXPECT_EQ(memoryLimitBytes("", b), "");
  EXPECT_EQ(b, size_t(3) << 30);
  EXPECT_EQ(memoryLimitBytes("1G", b), "");  // the flag wins over the environment
  EXPECT_EQ(b, size_t(1) << 30);
  setenv("EYETOOTH_MEMORY_LIMIT", "lots", 1);
  EXPECT_NE(memoryLimitBytes("", b).find("EYETOOTH_MEMORY_LIMIT"), std::string::npos);
  unsetenv("EYETOOTH_MEMORY_LIMIT");
  EXPECT_EQ(memoryLimitBytes("", b), "");
  if (physicalMemoryBytes() > 0) {
    EXPECT_EQ(b, physicalMemoryBytes() / 4 * 3);
  }
}

TEST(MemoryBudget, HugeTurntableIsRefusedNamingSizeEstimateAndLimit) {
  TurntableSettings s;
  s.width = s.height = 4096;
  s.supersample = 4;
  s.outputs = {"/tmp/eyetooth-never-written/f_####.exr"};
  s.memoryLimit = "16G";
  // 16384² rendered: the targets alone are 14 GiB; with the frames in flight far over 16 GiB.
  EXPECT_GT(turntableMemoryEstimate(s).total(), size_t(24) << 30);
  const std::string e = checkTurntableOutputs(s);
  for (const char* part : {"4096x4096", "supersample 4", "16384x16384", "needs about", "16 GiB", "--memory-limit"})
    EXPECT_NE(e.find(part), std::string::npos) << part << " missing from: " << e;
  // A modest job fits the same limit: the estimate is not a blanket refusal.
  s.width = 1280;
  s.height = 720;
  s.supersample = 2;
  EXPECT_LT(turntableMemoryEstimate(s).total(), size_t(4) << 30);
  EXPECT_EQ(checkMemory("x", turntableMemoryEstimate(s), size_t(16) << 30), "");
}

TEST(MemoryBudget, PipelineShapeMatchesTheEstimate) {
  TurntableSettings s;
  s.width = 1920;
  s.height = 1080;
  const PipelineShape p = pipelineShape(s);
  EXPECT_GE(p.slots, 1);
  EXPECT_EQ(p.writers, 2);
  const MemoryEstimate e = turntableMemoryEstimate(s);
  EXPECT_EQ(e.total(), estimateFrameMemory(1920, 1080, size_t(p.slots), p.queue, size_t(p.writers)).total());
  s.async = false;  // --no-async: one frame at a time
  EXPECT_EQ(turntableMemoryEstimate(s).total(), estimateFrameMemory(1920, 1080, 0, 0, 1).total());
}
