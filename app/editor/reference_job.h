// The editor's path-traced reference (issue 13 item 4, docs/EDITOR.md "Reference view"): one
// worker thread renders the current look with render/offline's PathTracer, progressively, and
// publishes the mean image after every pass; the UI shows it as B of the A/B compare. GL-free
// (tests/editor/test_reference_job.cpp runs it without a window).
//
// The UI calls update() every frame with what it wants traced. A change of the look, the size or
// the BRDF model stops the pass in flight at once (the tracer checks its cancel flag between
// rows) and restarts the trace once the request has stayed the same for `debounceS`, so a dragged
// slider does not restart it every frame. post.exposure and post.tonemap are display transforms:
// they never restart it (the image is kept linear at exposure 0, see displayReference()).
// The UI thread never waits on the worker: it only takes locks the worker holds for a copy, and
// joins it only in the destructor (the editor closing), after raising the cancel flag.
#pragma once
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "render/core/image.h"
#include "render/core/params.h"
#include "render/offline/path_tracer.h"

namespace eyetooth::editor {

// What the reference traces. Two requests that compare equal give the same image.
struct ReferenceRequest {
  Look look;                  // exposure and tone map are ignored (see referenceTraceLook)
  int width = 0, height = 0;  // pixels of the traced image
  PathSettings::Brdf brdf = PathSettings::Brdf::Physical;
  bool operator==(const ReferenceRequest& o) const {
    return width == o.width && height == o.height && brdf == o.brdf && look == o.look && look.baseDir == o.look.baseDir;
  }
  bool operator!=(const ReferenceRequest& o) const { return !(*this == o); }
};

// The look the tracer gets: `look` with the display-only parameters (post.*) at their defaults
// but exposure 0, so the traced image is linear radiance and a change of either does not restart.
Look referenceTraceLook(const Look& look);

// The display image (row 0 at the top, alpha 1) of a traced image for `look`: its exposure and
// tone map applied to the linear mean, as the raster's tone-map pass does.
Image displayReference(const Image& linear, const Look& look);

// Samples of the next pass after `done` of `target`: the total doubles (1, 1, 2, 4, ...), at most
// 16 per pass and, once a rate is known, about `passSeconds` of tracing at `samplesPerSecond`
// (pixel samples per second) over `pixels`, never below 1.
int referencePassSamples(int done, int target, double samplesPerSecond = 0.0, long pixels = 0,
                         double passSeconds = 2.0);

struct ReferenceProgress {
  bool active = false;      // a request is set (the reference is on)
  bool restarting = false;  // the look changed: waiting for it to settle, or building the new trace
  bool done = false;        // the current look reached the target
  int samples = 0;          // samples per pixel of the current request's image (0 while restarting)
  int target = 0;
  int width = 0, height = 0;   // of the current request
  double raysPerSecond = 0.0;  // of the current trace (tracing time only)
  double passFraction = 0.0;   // of the pass in flight
  int runs = 0;                // traces started since construction (a restart adds one)
  std::string error;           // why the current request cannot be traced ("" when fine)
};

class ReferenceJob {
 public:
  // `onPublish` is called on the worker thread after each new image (the editor wakes its event
  // loop with it); `threads` as PathSettings::threads (0: every core).
  explicit ReferenceJob(double debounceS = 0.15, std::function<void()> onPublish = {}, int threads = 0);
  ~ReferenceJob();  // cancels the pass in flight and joins the worker
  ReferenceJob(const ReferenceJob&) = delete;
  ReferenceJob& operator=(const ReferenceJob&) = delete;

  // Call every frame. `want` null: off (the trace and its image are dropped). `paused`: keep the
  // trace but add no samples (the compare shows A only). `nowS`: a steady clock in seconds.
  void update(const ReferenceRequest* want, int targetSpp, bool paused, double nowS);

  // The newest image (linear radiance at exposure 0, RGBA, row 0 at the top) when one was
  // published since the last call, with its sample count; else false. The image may belong to a
  // request older than the current one (it stays up while the new trace starts).
  bool takeImage(Image& out, int& samples);
  ReferenceProgress progress() const;

 private:
  void run();
  void startWorker();

  const double debounceS_;
  const std::function<void()> onPublish_;
  const int threads_;

  // UI-thread only: the request waiting for the debounce.
  std::optional<ReferenceRequest> pending_;
  double pendingSince_ = 0.0;

  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::thread worker_;
  std::atomic<bool> cancel_{false};
  bool quit_ = false;
  // The request the worker traces (guarded by mu_); gen_ counts commits.
  std::optional<ReferenceRequest> active_;
  uint64_t gen_ = 0;
  bool stale_ = false;  // the look moved on (debounce): trace nothing meanwhile
  bool paused_ = false;
  int target_ = 0;
  // Published by the worker (guarded by mu_).
  Image image_;
  bool imageNew_ = false;
  int imageSamples_ = 0;
  uint64_t imageGen_ = 0;  // the commit the image belongs to
  bool building_ = false;
  double raysPerSecond_ = 0.0;
  double passFraction_ = 0.0;
  int runs_ = 0;
  std::string error_;
  uint64_t errorGen_ = 0;
};

}  // namespace eyetooth::editor
