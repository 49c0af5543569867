// BackgroundImageJob (render/core/background_job.h): the latest request's image is returned
// once; a superseded request's image never is, even when it finishes after the newer one
// started. Ordering comes from promises, not sleeps.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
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
  // A failed key is not started again by the next frame's request, only after cancel().
  std::atomic<int> failures{0};
  auto failing = [&failures]() -> Image {
    ++failures;
    throw std::runtime_error("no memory");
  };
  job.request("worse", failing);
  job.wait();
  job.request("worse", failing);
  job.wait();
  EXPECT_EQ(failures.load(), 1) << "a failed request was retried";
  EXPECT_EQ(job.error(), "no memory");
  job.cancel();
  job.request("worse", failing);
  job.wait();
  EXPECT_EQ(failures.load(), 2);
}

// cancel(): what the environment does when the request goes back to the map already shown. The
// cancelled result never comes back, and the same key may be requested again at once.
TEST(BackgroundImageJob, CancelledRequestNeverReturnsAndTheSameKeyStartsAgain) {
  BackgroundImageJob job;
  std::promise<void> release;
  std::shared_future<void> r = release.get_future().share();
  std::atomic<bool> made{false};
  job.request("K", [r, &made] {
    r.wait();
    made = true;
    return tagged(4.0f);
  });
  job.cancel();
  EXPECT_FALSE(job.pending());
  EXPECT_EQ(job.pendingKey(), "");
  release.set_value();
  while (!made) std::this_thread::yield();
  job.wait();
  EXPECT_FALSE(job.ready());
  EXPECT_FALSE(job.take().has_value()) << "a cancelled request's result came back";
  std::atomic<int> runs{0};
  job.request("K", [&runs] {
    ++runs;
    return tagged(5.0f);
  });
  job.wait();
  EXPECT_EQ(runs.load(), 1) << "the same key after cancel() did not start again";
  const std::optional<Image> img = job.take();
  ASSERT_TRUE(img.has_value());
  EXPECT_EQ(img->pixels[0], 5.0f);
}

// wait(): blocks until the latest request is done (what a screenshot does with a map loading),
// and returns at once when nothing runs. Works for any result type.
TEST(BackgroundJob, WaitReturnsOnceTheLatestRequestIsDone) {
  BackgroundJob<std::string> job;
  job.wait();  // nothing running: returns
  std::promise<void> release;
  std::shared_future<void> r = release.get_future().share();
  job.request("S", [r] {
    r.wait();
    return std::string("loaded");
  });
  std::thread releaser([&release] { release.set_value(); });
  job.wait();
  releaser.join();
  EXPECT_FALSE(job.pending());
  const std::optional<std::string> s = job.take();
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(*s, "loaded");
}

// A job of many pieces asks `superseded` between them and stops once a newer request (or
// cancel()) has made its result one that is dropped: a new head's texture files no longer wait
// behind the last head's. The newer request's own result comes back as usual.
TEST(BackgroundJob, ASupersededJobCanStopEarly) {
  BackgroundJob<int> job;
  std::atomic<int> piecesA{0};
  std::atomic<bool> startedA{false}, sawSupersededA{false};
  using Job = BackgroundJob<int>;
  job.requestStoppable("A", [&](const Job::Superseded& superseded) {
    startedA = true;
    for (int i = 0; i < 100000; ++i) {  // ~100 s if never told
      if (superseded()) {
        sawSupersededA = true;
        break;
      }
      ++piecesA;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return -1;
  });
  while (!startedA) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_FALSE(sawSupersededA);
  job.requestStoppable("B", [](const Job::Superseded& superseded) { return superseded() ? -2 : 7; });
  job.wait();
  const std::optional<int> b = job.take();
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(*b, 7);
  for (int i = 0; i < 5000 && !sawSupersededA; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_TRUE(sawSupersededA) << "the superseded job never learnt it was";
  EXPECT_LT(piecesA.load(), 100000);
  // cancel() supersedes too.
  std::atomic<bool> sawCancel{false};
  job.requestStoppable("C", [&](const Job::Superseded& superseded) {
    while (!superseded()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    sawCancel = true;
    return 0;
  });
  job.cancel();
  for (int i = 0; i < 5000 && !sawCancel; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_TRUE(sawCancel);
}
