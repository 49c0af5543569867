#include "app/editor/reference_job.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "app/editor/worker_priority.h"
#include "render/core/scene_parts.h"

namespace eyetooth::editor {

Look referenceTraceLook(const Look& look) {
  Look l = look;
  l.resetGroup("post");
  l.setF(P::post_exposure, 0.0f);
  l.description.clear();  // says nothing about pixels
  return l;
}

Image displayReference(const Image& linear, const Look& look) {
  Image exposed = linear;
  const float k = std::exp2(look.f(P::post_exposure));
  for (size_t i = 0; i < exposed.pixels.size(); ++i)
    if (i % 4 != 3) exposed.pixels[i] *= k;
  return displayFromLinear(exposed, look);
}

int referencePassSamples(int done, int target, double samplesPerSecond, long pixels, double passSeconds) {
  if (done >= target) return 0;
  int n = std::clamp(done, 1, 16);
  if (samplesPerSecond > 0.0 && pixels > 0)
    n = std::min(n, std::max(1, int(samplesPerSecond * passSeconds / double(pixels))));
  return std::min(n, target - done);
}

ReferenceJob::ReferenceJob(double debounceS, std::function<void()> onPublish, int threads)
    : debounceS_(debounceS), onPublish_(std::move(onPublish)), threads_(threads) {}

ReferenceJob::~ReferenceJob() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    quit_ = true;
    cancel_ = true;
  }
  cv_.notify_all();
  if (worker_.joinable()) worker_.join();  // within a row of the pass, or the end of a scene build
}

void ReferenceJob::startWorker() {
  if (!worker_.joinable()) worker_ = std::thread([this] { run(); });
}

void ReferenceJob::update(const ReferenceRequest* want, int targetSpp, bool paused, double nowS) {
  std::lock_guard<std::mutex> lock(mu_);
  if (!want) {
    pending_.reset();
    if (!active_) return;
    active_.reset();
    ++gen_;
    stale_ = false;
    cancel_ = true;
    image_ = Image();
    imageNew_ = false;
    imageSamples_ = 0;
    cv_.notify_all();
    return;
  }
  startWorker();
  bool wake = false;
  if (paused != paused_) {
    if (paused) cancel_ = true;  // the samples of the pass in flight are dropped, the earlier ones kept
    paused_ = paused;
    wake = true;
  }
  if (std::max(1, targetSpp) != target_) {
    target_ = std::max(1, targetSpp);
    wake = true;
  }
  ReferenceRequest key{referenceTraceLook(want->look), want->width, want->height, want->brdf};
  key.look.baseDir = want->look.baseDir;
  if (active_ && *active_ == key) {
    pending_.reset();  // also a change taken back before it settled: the trace goes on
    if (stale_) {
      stale_ = false;
      wake = true;
    }
  } else {
    if (!pending_ || *pending_ != key) {
      pending_ = key;
      pendingSince_ = nowS;
      if (active_ && !stale_) {  // stop tracing a look that is no longer shown
        stale_ = true;
        cancel_ = true;
      }
    }
    if (!active_ || nowS - pendingSince_ >= debounceS_) {
      active_ = std::move(*pending_);
      pending_.reset();
      ++gen_;
      stale_ = false;
      cancel_ = true;
      wake = true;
    }
  }
  if (wake) cv_.notify_all();
}

bool ReferenceJob::takeImage(Image& out, int& samples) {
  std::lock_guard<std::mutex> lock(mu_);
  if (!imageNew_) return false;
  out = std::move(image_);
  image_ = Image();
  imageNew_ = false;
  samples = imageSamples_;
  return true;
}

ReferenceProgress ReferenceJob::progress() const {
  std::lock_guard<std::mutex> lock(mu_);
  ReferenceProgress p;
  p.active = active_.has_value();
  p.runs = runs_;
  p.target = target_;
  if (!active_) return p;
  p.width = active_->width;
  p.height = active_->height;
  p.error = errorGen_ == gen_ ? error_ : "";
  const bool current = imageGen_ == gen_ && !stale_ && !pending_;
  p.samples = current ? imageSamples_ : 0;
  p.restarting = p.error.empty() && (!current || building_);
  p.done = !p.restarting && p.error.empty() && p.samples >= target_;
  p.raysPerSecond = current ? raysPerSecond_ : 0.0;
  p.passFraction = current && !p.done && !paused_ ? passFraction_ : 0.0;
  return p;
}

void ReferenceJob::run() {
  lowerThisThreadsPriority();  // below the UI thread; the tracer's pool threads inherit it
  using Clock = std::chrono::steady_clock;
  SceneBuilder builder;  // the worker's own: the UI thread's builder is never shared
  std::unique_ptr<PathTracer> tracer;
  ReferenceRequest traced;
  uint64_t have = 0;           // the commit `tracer` (or its error) belongs to
  double traceSeconds = 0.0;   // spent in addSamples by `tracer` (rays per second)
  double sampleSeconds = 0.0;  // ... in the passes that completed (samples per second)
  for (;;) {
    ReferenceRequest req;
    uint64_t gen = 0;
    int target = 0;
    {
      std::unique_lock<std::mutex> lock(mu_);
      cv_.wait(lock, [&] {
        if (quit_) return true;
        if (!active_) return tracer != nullptr;  // off: drop the trace
        if (stale_ || paused_) return false;
        return have != gen_ || (tracer && tracer->samplesDone() < target_);
      });
      if (quit_) return;
      if (!active_) {
        lock.unlock();
        tracer.reset();
        continue;
      }
      req = *active_;
      gen = gen_;
      target = target_;
      cancel_ = false;  // raised again by any change after this point
    }
    if (have != gen) {
      tracer.reset();
      have = gen;
      {
        std::lock_guard<std::mutex> lock(mu_);
        building_ = true;
        ++runs_;
        raysPerSecond_ = passFraction_ = 0.0;
      }
      std::string error;
      try {
        const SceneParts& scene = builder.build(req.look);
        PathSettings settings;
        settings.brdf = req.brdf;
        settings.threads = threads_;
        tracer = std::make_unique<PathTracer>(scene, req.look, req.width, req.height, settings);
        traced = req;
        traceSeconds = sampleSeconds = 0.0;
      } catch (const std::exception& e) {
        error = e.what();
      }
      std::lock_guard<std::mutex> lock(mu_);
      building_ = false;
      if (!error.empty()) {
        error_ = "reference: " + error;
        errorGen_ = gen;
      }
      continue;  // a change during the build is seen before the first pass
    }
    const long pixels = long(traced.width) * traced.height;
    const double pixelSamplesPerSecond =
        sampleSeconds > 0.0 ? double(tracer->samplesDone()) * double(pixels) / sampleSeconds : 0.0;
    const int n = referencePassSamples(tracer->samplesDone(), target, pixelSamplesPerSecond, pixels);
    const auto t0 = Clock::now();
    bool ok = false;
    std::string error;
    try {
      ok = tracer->addSamples(
          n,
          [&](double f) {
            std::lock_guard<std::mutex> lock(mu_);
            passFraction_ = f;
          },
          &cancel_);
    } catch (const std::exception& e) {
      error = e.what();
    }
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    traceSeconds += seconds;
    if (ok) sampleSeconds += seconds;
    if (!error.empty()) {
      tracer.reset();
      std::lock_guard<std::mutex> lock(mu_);
      error_ = "reference: " + error;
      errorGen_ = gen;
      continue;
    }
    if (!ok) continue;  // cancelled: the earlier samples stay
    Image img = tracer->beauty();
    {
      std::lock_guard<std::mutex> lock(mu_);
      image_ = std::move(img);
      imageNew_ = true;
      imageSamples_ = tracer->samplesDone();
      imageGen_ = gen;
      raysPerSecond_ = traceSeconds > 0.0 ? double(tracer->rays()) / traceSeconds : 0.0;
      passFraction_ = 0.0;
    }
    if (onPublish_) onPublish_();
  }
}

}  // namespace eyetooth::editor
