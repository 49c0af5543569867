// The turntable exporter: one class for the CLI (eyetooth turntable), the benchmark and the
// editor's export dialog. It drives a Renderer on the calling thread (which owns the GL
// context) and writes frames on writer threads. docs/TURNTABLE.md has the whole contract.
//
//   TurntableExporter ex(renderer, look, settings);
//   if (auto e = ex.checkOutputs(); !e.empty()) ...   // no GL, no rendering: usage errors
//   ex.prepare();                                     // resume scan (reads existing frames)
//   while (ex.step()) { /* UI: ex.progress(); ex.cancel() from a button */ }
//   ex.writeManifest(...);                            // or let run() do all of it
//
// step() renders at most one frame per call, so an editor can call it once per UI frame
// and stay responsive. Cancel with cancel() or the flag given to run(); frames already
// rendered are finished and written, nothing else is started, step() then returns false.
#pragma once
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "app/export/frame_encoder.h"
#include "app/export/turntable_settings.h"
#include "render/core/memory_budget.h"
#include "render/gl/async_readback.h"

namespace eyetooth {

struct ExportProgress {
  int done = 0;      // frames finished this run (written or skipped)
  int total = 0;     // frames in the range
  int skipped = 0;   // of done: already complete (--resume)
  int written = 0;   // of done: rendered and written
  int lastFrame = 0;
  std::string lastFile;
  double elapsedS = 0.0, fps = 0.0, etaS = 0.0;  // fps over written frames; eta < 0: unknown
};

struct FrameRecord {
  int frame = 0;
  bool skipped = false;
  double angleDeg = 0.0, pupilMm = 0.0;
  double renderMs = 0.0;  // main thread: render + readback submission (+ sync reads)
  double readMs = 0.0;    // main thread: waiting for / copying the readback
  double encodeMs = 0.0;  // writer thread: conversion, filter, encode, write
  double totalMs = 0.0;   // from the start of the frame's render to its last file renamed
  std::vector<std::string> files;
};

// How many frames the pipeline holds at once (TurntableExporter sizes itself with this, and
// the memory estimate counts the same frames): PBO ring slots, queued jobs, writer threads.
struct PipelineShape {
  int slots = 1, writers = 1;
  size_t queue = 1;
};
PipelineShape pipelineShape(const TurntableSettings& settings);
// Memory the turntable needs (render/core/memory_budget.h), before anything is allocated.
MemoryEstimate turntableMemoryEstimate(const TurntableSettings& settings);

// The checks of TurntableExporter::checkOutputs(), callable before a GL context exists,
// including the memory estimate against the limit.
std::string checkTurntableOutputs(const TurntableSettings& settings);

class TurntableExporter {
public:
  TurntableExporter(Renderer& renderer, const Look& base, const TurntableSettings& settings);
  ~TurntableExporter();  // cancels, finishes frames in flight, joins the writers
  TurntableExporter(const TurntableExporter&) = delete;
  TurntableExporter& operator=(const TurntableExporter&) = delete;

  // Settings, patterns, folders, existing files (without resume/overwrite); "" or one line.
  // Needs no GL and renders nothing.
  std::string checkOutputs();
  // Validates existing frames for --resume (header, size, channels, every scanline) and
  // removes dead writers' temporary files. Call after checkOutputs(), before step().
  // Returns "" or a one-line error (e.g. the manifest was written with other settings).
  std::string prepare();
  // Renders the next frame and hands finished work on; false once every frame is written
  // (or, after cancel(), once the frames in flight are). Throws std::runtime_error on a
  // failed render or write (after stopping the writers).
  bool step();
  // checkOutputs + prepare + step until done, reporting after each finished frame.
  // Returns "" or the error; cancelled() tells an interruption apart.
  std::string run(const std::atomic<bool>* cancelFlag, const std::function<void(const ExportProgress&)>& onProgress);

  // Called on the step() thread after each finished frame (run() installs its callback here).
  void setProgressCallback(std::function<void(const ExportProgress&)> cb) { onProgress_ = std::move(cb); }
  void cancel() { cancel_ = true; }
  bool cancelled() const { return cancel_; }
  const ExportProgress& progress() const { return progress_; }
  const std::vector<FrameRecord>& records() const { return records_; }
  const TurntableSettings& settings() const { return s_; }
  std::string manifestPath() const;
  std::vector<std::string> exrChannels() const { return exrChannelNames(aovs_, s_.cryptomatte); }

  // The manifest beside the frames (atomic). status: "complete", "interrupted", "failed".
  struct ManifestInfo {
    std::string status, error;
    std::string presetPath, presetHash;  // hash of the preset file's bytes ("" without one)
    std::string glVendor, glRenderer, glVersion, glPlatform;
    std::vector<std::string> commandLine;
  };
  void writeManifest(const ManifestInfo& info) const;

private:
  void startWriters();
  void stopWriters();
  void submitToWriters(std::unique_ptr<FrameJob> job);
  void collectOne();
  void pollFinished();
  void finishRecord(const EncodedFrame& e);
  void advancePupilTo(int frame);

  Renderer& renderer_;
  Look base_;
  TurntableSettings s_;
  EncodeSettings enc_;
  std::vector<FramePattern> patterns_;
  std::vector<Aov> aovs_;
  bool hasExr_ = false, hasDisplay_ = false, checked_ = false, prepared_ = false, begun_ = false;

  std::vector<int> todo_;  // frames to render, in order
  size_t next_ = 0;
  int pupilFrame_ = 0;     // last frame the pupil was advanced to (Animate)
  std::vector<FrameRecord> records_;
  ExportProgress progress_;
  std::function<void(const ExportProgress&)> onProgress_;  // set by run(): called per finished frame
  std::chrono::steady_clock::time_point started_;
  std::atomic<bool> cancel_{false};

  std::unique_ptr<AsyncReadback> readback_;
  std::deque<std::unique_ptr<FrameJob>> inReadback_;  // submitted to readback_, oldest first

  // Writers: a bounded queue (back-pressure on the renderer), results back under the lock.
  std::vector<std::thread> writers_;
  std::mutex mu_;
  std::condition_variable cvWork_, cvSpace_;  // work for writers; room in the queue (or an error)
  std::deque<std::unique_ptr<FrameJob>> queue_;
  size_t queueCapacity_ = 2;
  int busy_ = 0;
  bool stopping_ = false;
  std::vector<FrameRecord> finished_;
  // Raw buffers of encoded frames, filled again by the next collect() (at most one per writer).
  std::vector<std::vector<std::vector<unsigned char>>> spareRaw_;
  size_t spareCap_ = 1;
  std::string writerError_;
};

}  // namespace eyetooth
