// BackgroundImageJob (render/core/background_job.h): the latest request's image is returned
// once; a superseded request's image never is, even when it finishes after the newer one
// started. Ordering comes from promises, not sleeps.
#include <gtest/gtest.h>

#include <atomic>
#include <future>
#include <thread>

#include "render/core/background_job.h"

using namespace eyetooth;

namespace {

Image tagged(float v) {
  Image img(1, 1, 4);
  img.pixels[0] = v;
  return img;
}

}  // namespace

TEST(BackgroundImageJob, SupersededResultIsNeverReturned) {
  BackgroundImageJob job;
  std::promise<void> releaseA, releaseB;
  std::shared_future<void> a = releaseA.get_future().share(), b = releaseB.get_future().share();
  std::atomic<bool> aMade{false};
  job.request("A", [a, &aMade] {
    a.wait();
    aMade = true;
    return tagged(1.0f);
  });
  job.request("B", [b] {
    b.wait();
    return tagged(2.0f);
  });
  EXPECT_EQ(job.pendingKey(), "B");
  releaseA.set_value();  // A finishes while B is the latest request
  while (!aMade) std::this_thread::yield();
  EXPECT_FALSE(job.take().has_value());
  EXPECT_TRUE(job.pending());
  releaseB.set_value();
  while (job.pending()) std::this_thread::yield();
  ASSERT_TRUE(job.ready());
  const std::optional<Image> img = job.take();
  ASSERT_TRUE(img.has_value());
  EXPECT_EQ(img->pixels[0], 2.0f);
  EXPECT_FALSE(job.take().has_value());  // returned once
}

TEST(BackgroundImageJob, SameKeyIsNotStartedTwiceAndErrorsComeBack) {
  BackgroundImageJob job;
  std::atomic<int> runs{0};
  std::promise<void> release;
  std::shared_future<void> r = release.get_future().share();
  auto make = [&runs, r] {
    ++runs;
    r.wait();
    return tagged(3.0f);
  };
  job.request("K", make);
  job.request("K", make);
  release.set_value();
  while (job.pending()) std::this_thread::yield();
  EXPECT_EQ(runs.load(), 1);
  EXPECT_TRUE(job.take().has_value());

  job.request("bad", []() -> Image { throw std::runtime_error("no memory"); });
  while (job.pending()) std::this_thread::yield();
  EXPECT_FALSE(job.take().has_value());
  EXPECT_EQ(job.error(), "no memory");
}
