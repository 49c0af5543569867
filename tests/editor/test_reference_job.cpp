// The editor's path-traced reference job (app/editor/reference_job.h) without a window: the pass
// schedule, what restarts the trace and what does not (exposure, tone map, a change taken back
// within the debounce), the debounce on an injected clock, turning it off, that the UI-side
// calls return at once while a pass runs, and the script verbs and B switching around it. The scene is the generated
// reference sphere at a few dozen pixels, so each trace takes a fraction of a second.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <thread>

#include "app/editor/editor_state.h"
#include "app/editor/reference_job.h"
#include "app/editor/reference_view.h"
#include "app/editor/script.h"
#include "render/core/preset.h"

using namespace eyetooth;
using namespace eyetooth::editor;

namespace {

using Clock = std::chrono::steady_clock;

// The shipped reference sphere (presets/reference-sphere.json): the sphere fills the frame.
Look sphereLook() {
  Look l;
  loadPresetFile(std::string(EYETOOTH_SOURCE_DIR) + "/presets/reference-sphere.json", l);
  return l;
}

ReferenceRequest request(const Look& look, int w = 24, int h = 16) {
  return ReferenceRequest{look, w, h, PathSettings::Brdf::Physical};
}

// Polls until `pred` holds or `seconds` pass (the trace runs on the job's own thread).
template <class Pred>
bool waitFor(Pred pred, double seconds = 60.0) {
  const auto end = Clock::now() + std::chrono::duration<double>(seconds);
  while (Clock::now() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return pred();
}

double meanRgb(const Image& img) {
  double s = 0.0;
  for (size_t i = 0; i < img.pixels.size(); i += 4) s += img.pixels[i] + img.pixels[i + 1] + img.pixels[i + 2];
  return img.pixels.empty() ? 0.0 : s / (3.0 * double(img.pixels.size() / 4));
}

}  // namespace

TEST(ReferencePass, TheTotalDoublesUpToSixteenAPassAndStopsAtTheTarget) {
  int done = 0;
  std::vector<int> passes;
  while (int n = referencePassSamples(done, 100)) {
    passes.push_back(n);
    done += n;
  }
  EXPECT_EQ(passes, (std::vector<int>{1, 1, 2, 4, 8, 16, 16, 16, 16, 16, 4}));
  EXPECT_EQ(done, 100);
  // A measured rate keeps a pass near two seconds: 1e5 pixel samples/s over 1e5 pixels = 2 spp.
  EXPECT_EQ(referencePassSamples(8, 256, 1e5, 100000), 2);
  EXPECT_EQ(referencePassSamples(8, 256, 1e3, 100000), 1);  // never below one
}

TEST(ReferenceTraceLook, DisplayParametersAndTheDescriptionDoNotChangeWhatIsTraced) {
  Look a = sphereLook(), b = a;
  b.setF(P::post_exposure, 2.5f);
  b.setI(P::post_tonemap, 0);
  b.description = "another sentence";
  EXPECT_EQ(referenceTraceLook(a), referenceTraceLook(b));
  EXPECT_FLOAT_EQ(referenceTraceLook(b).f(P::post_exposure), 0.0f);
  b.setF(P::light0_intensity, a.f(P::light0_intensity) * 2.0f);
  EXPECT_NE(referenceTraceLook(a), referenceTraceLook(b));
}

TEST(ReferenceTraceLook, DisplayAppliesExposureThenTheToneMap) {
  Image linear(1, 1, 4);
  linear.pixels = {0.25f, 0.25f, 0.25f, 1.0f};
  Look look;
  look.setI(P::post_tonemap, 0);  // none: sRGB encoding only
  look.setF(P::post_exposure, 1.0f);
  const Image d = displayReference(linear, look);
  // sRGB of 0.5 (IEC 61966-2-1): 1.055 * 0.5^(1/2.4) - 0.055.
  EXPECT_NEAR(d.pixels[0], 1.055 * std::pow(0.5, 1.0 / 2.4) - 0.055, 1e-5);
  EXPECT_FLOAT_EQ(d.pixels[3], 1.0f);
}

TEST(ReferenceJob, TracesToTheTargetRestartsOnAChangeAndNotOnExposure) {
  ReferenceJob job(0.15);
  const Look look = sphereLook();
  const ReferenceRequest r1 = request(look);
  double t = 1000.0;             // the job's clock is the caller's: the debounce is tested without sleeping
  job.update(&r1, 4, false, t);  // the first request starts at once
  ASSERT_TRUE(waitFor([&] { return job.progress().done || !job.progress().error.empty(); }));
  ReferenceProgress p = job.progress();
  ASSERT_EQ(p.error, "");
  EXPECT_EQ(p.samples, 4);
  EXPECT_EQ(p.runs, 1);
  EXPECT_EQ(p.width, 24);
  EXPECT_GT(p.raysPerSecond, 0.0);
  Image img;
  int samples = 0;
  ASSERT_TRUE(job.takeImage(img, samples));
  EXPECT_EQ(samples, 4);
  EXPECT_EQ(img.width, 24);
  const double mean1 = meanRgb(img);
  EXPECT_GT(mean1, 0.02) << "the lit sphere is not black (about 0.05 at 16 spp)";
  EXPECT_FALSE(job.takeImage(img, samples)) << "an image is returned once";

  // Exposure and tone map are the display's: the trace goes on.
  Look brighter = look;
  brighter.setF(P::post_exposure, 2.0f);
  brighter.setI(P::post_tonemap, 0);
  const ReferenceRequest r2 = request(brighter);
  job.update(&r2, 4, false, t += 0.01);
  p = job.progress();
  EXPECT_FALSE(p.restarting);
  EXPECT_EQ(p.samples, 4);
  EXPECT_EQ(p.runs, 1);

  // A light change: the shown samples drop at once, the trace restarts after the debounce.
  Look lit = look;
  lit.setF(P::light0_intensity, look.f(P::light0_intensity) * 3.0f);
  const ReferenceRequest r3 = request(lit);
  job.update(&r3, 4, false, t += 0.01);
  p = job.progress();
  EXPECT_TRUE(p.restarting);
  EXPECT_EQ(p.samples, 0);
  job.update(&r3, 4, false, t += 0.1);  // still within 0.15 s of the change
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(job.progress().runs, 1) << "no restart before the look has settled";
  job.update(&r3, 4, false, t += 0.1);
  ASSERT_TRUE(waitFor([&] { return job.progress().done; }));
  p = job.progress();
  EXPECT_EQ(p.runs, 2);
  EXPECT_EQ(p.samples, 4);
  ASSERT_TRUE(job.takeImage(img, samples));
  EXPECT_GT(meanRgb(img), mean1 * 1.5) << "three times the key light";

  // A change taken back before it settled (an undo during the debounce): no restart.
  Look other = lit;
  other.setF(P::camera_fov, lit.f(P::camera_fov) + 5.0f);
  const ReferenceRequest r4 = request(other);
  job.update(&r4, 4, false, t += 0.01);
  EXPECT_TRUE(job.progress().restarting);
  job.update(&r3, 4, false, t += 0.05);
  p = job.progress();
  EXPECT_FALSE(p.restarting);
  EXPECT_EQ(p.samples, 4);
  EXPECT_EQ(p.runs, 2);

  // A higher target continues the same trace.
  job.update(&r3, 6, false, t += 0.01);
  ASSERT_TRUE(waitFor([&] { return job.progress().samples == 6; }));
  EXPECT_EQ(job.progress().runs, 2);

  // A new size is a new trace.
  const ReferenceRequest r5 = request(lit, 12, 8);
  job.update(&r5, 2, false, t += 0.01);
  job.update(&r5, 2, false, t += 0.2);
  ASSERT_TRUE(waitFor([&] { return job.progress().done; }));
  EXPECT_EQ(job.progress().width, 12);
  EXPECT_EQ(job.progress().runs, 3);

  job.update(nullptr, 0, false, t += 0.01);
  p = job.progress();
  EXPECT_FALSE(p.active);
  EXPECT_EQ(p.samples, 0);
  EXPECT_FALSE(job.takeImage(img, samples));
}

TEST(ReferenceJob, TheCallerNeverWaitsForAPass) {
  // A large trace with a far target: update(), progress() and the destructor all return while a
  // pass is in flight. Bounds are generous (0.25 s per call, 5 s for the destructor's join,
  // which waits for at most one row of the pass or the end of the scene build) because the test
  // machine's two cores are shared; a call that waited for a pass would take seconds.
  double worstCall = 0.0;
  auto job = std::make_unique<ReferenceJob>(0.15);
  const ReferenceRequest r = request(sphereLook(), 320, 240);
  double t = 0.0;
  job->update(&r, 1024, false, t);
  ASSERT_TRUE(waitFor([&] { return job->progress().samples >= 1; }));
  for (int i = 0; i < 40; ++i) {
    const auto t0 = Clock::now();
    job->update(&r, 1024, false, t += 0.016);
    (void)job->progress();
    worstCall = std::max(worstCall, std::chrono::duration<double>(Clock::now() - t0).count());
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_FALSE(job->progress().done);
  const auto t0 = Clock::now();
  job.reset();
  const double destroy = std::chrono::duration<double>(Clock::now() - t0).count();
  EXPECT_LT(worstCall, 0.25);
  EXPECT_LT(destroy, 5.0);
}

TEST(ReferenceJob, ABadSceneIsReportedNotThrown) {
  ReferenceJob job(0.0);
  Look look;
  look[P::scene_mesh].path = "/nonexistent/head.obj";
  const ReferenceRequest r = request(look);
  job.update(&r, 2, false, 0.0);
  ASSERT_TRUE(waitFor([&] { return !job.progress().error.empty(); }));
  EXPECT_NE(job.progress().error.find("reference:"), std::string::npos) << job.progress().error;
  EXPECT_FALSE(job.progress().restarting);
}

namespace {
std::string runScript(EditorState& s, const std::string& text) {
  std::vector<ScriptAction> actions;
  if (auto e = parseScript(text, "t.txt", actions); !e.empty()) return e;
  for (const auto& a : actions) {
    int wait = 0;
    std::string err;
    if (runScriptAction(s, a, wait, err) == ScriptStep::Failed) return std::to_string(a.line) + ": " + err;
  }
  return "";
}
}  // namespace

TEST(ReferenceB, TurningItOffGivesBackTheBItReplaced) {
  EditorState s;
  EXPECT_EQ(runScript(s,
                      "snapshot-b\nview diff\nreference on\nreference-spp 32\nreference-brdf spec\n"
                      "reference-scale 0.25\n"),
            "");
  EXPECT_TRUE(referenceIsB(s.compare));
  EXPECT_EQ(s.compare.mode, ViewMode::Difference);
  EXPECT_EQ(s.compare.reference.targetSpp, 32);
  EXPECT_EQ(s.compare.reference.brdf, 1);
  EXPECT_FLOAT_EQ(s.compare.reference.scale, 0.25f);
  EXPECT_EQ(runScript(s, "reference off\n"), "");
  EXPECT_FALSE(referenceIsB(s.compare));
  EXPECT_TRUE(s.compare.hasB);
  EXPECT_EQ(s.compare.bLabel, "snapshot");

  EditorState fresh;  // no B before: off leaves none, and the view goes back to A
  EXPECT_EQ(runScript(fresh, "reference on\n"), "");
  EXPECT_EQ(fresh.compare.mode, ViewMode::Split);
  EXPECT_EQ(runScript(fresh, "reference off\n"), "");
  EXPECT_FALSE(fresh.compare.hasB);
  EXPECT_EQ(fresh.compare.mode, ViewMode::A);
}

TEST(ReferenceB, ScriptVerbsCheckTheirArguments) {
  EditorState s;
  EXPECT_EQ(runScript(s, "reference maybe\n"), "1: reference: expected on or off");
  EXPECT_EQ(runScript(s, "reference-spp 0\n"), "1: reference-spp: expected a whole number of samples, 1..1048576");
  EXPECT_EQ(runScript(s, "reference-scale 2\n"), "1: reference-scale: expected a fraction in (0, 1]");
  EXPECT_EQ(runScript(s, "wait-reference 4\n"), "1: wait-reference: the reference is off (reference on first)");
  s.compare.reference.samples = 3;
  EXPECT_EQ(runScript(s, "reference on\nexpect-reference-below 4\nexpect-reference-below 3\n"),
            "3: expected fewer than 3 samples of the current look, have 3");
}
