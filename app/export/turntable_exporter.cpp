#include "app/export/turntable_exporter.h"
#include "app/timing.h"

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <map>
#include <set>
#include <stdexcept>

#include "render/core/atomic_file.h"
#include "render/core/exr_writer.h"
#include "render/core/json_path.h"
#include "render/core/preset.h"

#ifndef EYETOOTH_VERSION
#define EYETOOTH_VERSION "0.0.0"
#endif

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

namespace eyetooth {

namespace {

using Clock = SteadyClock;

// Frames held in the pipeline stay under this many bytes (readback slots + queue + writers).
constexpr size_t kPipelineBudgetBytes = size_t(4) << 30;

}  // namespace

PipelineShape pipelineShape(const TurntableSettings& s) {
  PipelineShape p;
  const size_t px = size_t(s.width) * s.supersample * size_t(s.height) * s.supersample;
  const size_t frameBytes = px * (kRawBytesPerPixel + kConvertedBytesPerPixel);
  const size_t maxFrames = std::max<size_t>(3, kPipelineBudgetBytes / std::max<size_t>(frameBytes, 1));
  p.writers = int(std::min<size_t>(size_t(std::max(s.writerThreads, 1)), std::max<size_t>(1, maxFrames / 3)));
  p.slots = maxFrames >= 6 ? 2 : 1;
  p.queue = std::max<size_t>(1, std::min<size_t>(size_t(p.writers), maxFrames - size_t(p.slots + p.writers)));
  return p;
}

MemoryEstimate turntableMemoryEstimate(const TurntableSettings& s) {
  const int w = s.width * s.supersample, h = s.height * s.supersample;
  if (!s.async) return estimateFrameMemory(w, h, 0, 0, 1);
  const PipelineShape p = pipelineShape(s);
  return estimateFrameMemory(w, h, size_t(p.slots), p.queue, size_t(p.writers));
}

TurntableExporter::TurntableExporter(Renderer& renderer, const Look& base, const TurntableSettings& settings)
    : renderer_(renderer), base_(base), s_(settings) {}

TurntableExporter::~TurntableExporter() {
  cancel_ = true;
  try {
    while (!inReadback_.empty()) collectOne();
  } catch (...) {
  }
  stopWriters();
}

std::string TurntableExporter::manifestPath() const {
  if (!s_.manifestPath.empty()) return s_.manifestPath;
  return patterns_.empty() ? std::string() : turntableManifestPath(s_, patterns_[0]);
}

namespace {

struct OutputCheck {
  std::vector<FramePattern> patterns;
  bool hasExr = false, hasDisplay = false;
};

std::string checkOutputsInto(const TurntableSettings& s, OutputCheck& out) {
  if (auto e = validateSettings(s); !e.empty()) return e;
  size_t limit = 0;
  if (auto e = memoryLimitBytes(s.memoryLimit, limit); !e.empty()) return e;
  const std::string what = std::to_string(s.width) + "x" + std::to_string(s.height) +
                           (s.supersample > 1 ? " with supersample " + std::to_string(s.supersample) + " (" +
                                                    std::to_string(s.width * s.supersample) + "x" +
                                                    std::to_string(s.height * s.supersample) + " rendered)"
                                              : std::string());
  if (auto e = checkMemory("a turntable of " + what, turntableMemoryEstimate(s), limit); !e.empty()) return e;
  std::set<std::string> firstNames;
  for (const std::string& o : s.outputs) {
    FramePattern p;
    if (auto e = p.parse(o); !e.empty()) return e;
    if (!p.hasToken() && s.range.count() > 1)
      return "output pattern '" + o + "' has no frame number (add #### or %04d) but " +
             std::to_string(s.range.count()) + " frames are rendered";
    const std::string first = p.expand(s.range.first);
    const ImageFileKind kind = imageFileKindFor(first);
    if (kind != ImageFileKind::Exr && kind != ImageFileKind::Png && kind != ImageFileKind::Jpeg)
      return "output pattern '" + o + "': unknown image extension (use .exr, .png or .jpg)";
    if (auto e = makeOutputFolder(first); !e.empty()) return e;  // as Blender: missing folders are made
    if (auto e = checkWritableImagePath(first); !e.empty()) return e;
    if (!firstNames.insert(first).second) return "output pattern '" + o + "' is given twice";
    (kind == ImageFileKind::Exr ? out.hasExr : out.hasDisplay) = true;
    out.patterns.push_back(p);
  }
  const fs::path manifest(turntableManifestPath(s, out.patterns[0]));
  if (firstNames.count(manifest.string())) return "the manifest '" + manifest.string() + "' would overwrite a frame";
  if (auto d = manifest.parent_path(); !d.empty() && !fs::is_directory(d))
    return "manifest '" + manifest.string() + "': directory '" + d.string() + "' does not exist";
  if (!s.resume && !s.overwrite) {
    for (int f = s.range.first; f <= s.range.last; ++f)
      for (const FramePattern& p : out.patterns) {
        const std::string path = p.expand(f);
        std::error_code ec;
        if (fs::exists(path, ec))
          return "'" + path + "' already exists: use --resume to keep complete frames or --overwrite to replace them";
      }
  }
  return "";
}

}  // namespace

std::string checkTurntableOutputs(const TurntableSettings& s) {
  OutputCheck c;
  return checkOutputsInto(s, c);
}

std::string TurntableExporter::checkOutputs() {
  OutputCheck c;
  if (auto e = checkOutputsInto(s_, c); !e.empty()) return e;
  patterns_ = c.patterns;
  hasExr_ = c.hasExr;
  hasDisplay_ = c.hasDisplay;
  enc_.width = s_.width;
  enc_.height = s_.height;
  enc_.supersample = s_.supersample;
  enc_.transparent = s_.transparent;
  enc_.compression = s_.compression;
  enc_.cryptomatte = s_.cryptomatte;
  enc_.outputs = patterns_;
  enc_.software = std::string("eyetooth ") + EYETOOTH_VERSION;
  checked_ = true;
  return "";
}

std::string TurntableExporter::prepare() {
  if (!checked_) throw std::logic_error("TurntableExporter::prepare before checkOutputs");
  aovs_.clear();
  if (hasExr_)
    if (auto e = parseAovList(s_.aovs, renderer_.availableAovs(), aovs_); !e.empty()) return e;
  todo_.clear();
  records_.clear();
  progress_ = ExportProgress();
  progress_.total = s_.range.count();
  progress_.etaS = -1.0;  // unknown until a frame is written
  if (s_.resume) {
    const std::string m = manifestPath();
    std::error_code ec;
    if (fs::exists(m, ec)) {
      try {
        const json j = json::parse(readFile(m, size_t(64) << 20));
        const std::string theirs = j.value("pixel_settings_hash", "");
        if (theirs != pixelSettingsHash(base_, s_))
          return "'" + m + "' records frames made with other settings (look, turn, size or filter): "
                 "use --overwrite to start again, or the original settings to resume";
      } catch (const std::exception& e) {
        return "'" + m + "': cannot read the manifest to resume: " + std::string(e.what()).substr(0, 200);
      }
    }
  }
  std::map<std::string, std::set<std::string>> names;  // directory -> our file names in it
  for (int f = s_.range.first; f <= s_.range.last; ++f)
    for (const FramePattern& p : patterns_) {
      const fs::path path(p.expand(f));
      names[path.parent_path().string()].insert(path.filename().string());
    }
  for (auto& [dir, files] : names) removeStaleTemporaries(dir, files);
  std::vector<std::string> exrChannels = exrChannelNames(aovs_, s_.cryptomatte);
  for (int f = s_.range.first; f <= s_.range.last; ++f) {
    bool complete = s_.resume;
    std::vector<std::string> files;
    for (const FramePattern& p : patterns_) {
      const std::string path = p.expand(f);
      files.push_back(path);
      if (!complete) continue;
      const ImageFileKind kind = imageFileKindFor(path);
      std::vector<std::string> want = kind == ImageFileKind::Exr ? exrChannels : std::vector<std::string>{"R", "G", "B"};
      if (kind == ImageFileKind::Png && s_.transparent) want.push_back("A");
      if (!validateImageFile(path, s_.width, s_.height, want).empty()) complete = false;
    }
    if (complete) {
      FrameRecord r;
      r.frame = f;
      r.skipped = true;
      r.angleDeg = frameAngleDeg(s_, f);
      r.files = files;
      records_.push_back(r);
      ++progress_.done;
      ++progress_.skipped;
    } else {
      todo_.push_back(f);
    }
  }
  next_ = 0;
  pupilFrame_ = 0;
  prepared_ = true;
  return "";
}

void TurntableExporter::startWriters() {
  const PipelineShape shape = pipelineShape(s_);
  const int writers = shape.writers;
  queueCapacity_ = shape.queue;
  spareCap_ = size_t(writers);  // a writer's buffers, counted in the memory estimate as it encodes
  readback_ = std::make_unique<AsyncReadback>(shape.slots);
  stopping_ = false;
  for (int i = 0; i < writers; ++i)
    writers_.emplace_back([this] {
      for (;;) {
        std::unique_ptr<FrameJob> job;
        {
          std::unique_lock<std::mutex> lock(mu_);
          cvWork_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
          if (queue_.empty()) return;
          job = std::move(queue_.front());
          queue_.pop_front();
          ++busy_;
        }
        cvSpace_.notify_one();
        FrameRecord r;
        std::string error;
        try {
          const EncodedFrame e = encodeFrame(*job, enc_);
          r.frame = job->frame;
          r.angleDeg = frameAngleDeg(s_, job->frame);
          r.pupilMm = job->pupilMm;
          r.renderMs = job->renderMs;
          r.readMs = job->readMs;
          r.encodeMs = e.encodeMs;
          r.totalMs = msSince(job->started);
          r.files = e.files;
        } catch (const std::exception& ex) {
          error = ex.what();
        }
        {
          std::lock_guard<std::mutex> lock(mu_);
          if (spareRaw_.size() < spareCap_) spareRaw_.push_back(std::move(job->raw));
          if (!error.empty()) {
            if (writerError_.empty()) writerError_ = error;
          } else {
            finished_.push_back(std::move(r));
          }
          --busy_;
        }
        cvSpace_.notify_all();  // a renderer waiting for room must also see an error
      }
    });
}

void TurntableExporter::stopWriters() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stopping_ = true;
  }
  cvWork_.notify_all();
  cvSpace_.notify_all();
  for (auto& t : writers_) t.join();
  writers_.clear();
}

void TurntableExporter::submitToWriters(std::unique_ptr<FrameJob> job) {
  std::unique_lock<std::mutex> lock(mu_);
  cvSpace_.wait(lock, [this] { return queue_.size() < queueCapacity_ || stopping_ || !writerError_.empty(); });
  if (stopping_ || !writerError_.empty()) return;  // the export is failing: drop the frame
  queue_.push_back(std::move(job));
  lock.unlock();
  cvWork_.notify_one();
}

void TurntableExporter::collectOne() {
  const auto t0 = Clock::now();
  std::vector<std::vector<unsigned char>> reuse;
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (!spareRaw_.empty()) {
      reuse = std::move(spareRaw_.back());
      spareRaw_.pop_back();
    }
  }
  ReadbackFrame rf = readback_->collect(std::move(reuse));
  std::unique_ptr<FrameJob> job = std::move(inReadback_.front());
  inReadback_.pop_front();
  job->raw = std::move(rf.data);
  job->readMs = msSince(t0);
  submitToWriters(std::move(job));
}

void TurntableExporter::pollFinished() {
  std::vector<FrameRecord> done;
  {
    std::lock_guard<std::mutex> lock(mu_);
    done.swap(finished_);
  }
  for (FrameRecord& r : done) {
    finishRecord({r.frame, r.files, r.encodeMs});
    records_.push_back(std::move(r));
  }
}

void TurntableExporter::finishRecord(const EncodedFrame& e) {
  ++progress_.done;
  ++progress_.written;
  progress_.lastFrame = e.frame;
  progress_.lastFile = e.files.empty() ? "" : e.files[0];
  progress_.elapsedS = msSince(started_) / 1000.0;
  progress_.fps = progress_.elapsedS > 0 ? progress_.written / progress_.elapsedS : 0.0;
  progress_.etaS = progress_.fps > 0 ? (progress_.total - progress_.done) / progress_.fps : -1.0;
  if (onProgress_) onProgress_(progress_);
}

void TurntableExporter::advancePupilTo(int frame) {
  if (s_.pupil == PupilMode::Settle) {
    renderer_.updatePupil(frameLook(base_, s_, frame), -1.0);
    return;
  }
  // Replay from frame 1 so the pupil of frame f does not depend on which frames this run renders.
  for (int k = pupilFrame_ + 1; k <= frame; ++k)
    renderer_.updatePupil(frameLook(base_, s_, k), k == 1 ? -1.0 : 1.0 / s_.fps);
  pupilFrame_ = frame;
}

bool TurntableExporter::step() {
  if (!prepared_) throw std::logic_error("TurntableExporter::step before prepare");
  if (!begun_) {
    begun_ = true;
    started_ = Clock::now();
    if (s_.async) startWriters();
  }
  auto fail = [this](const std::string& e) {
    cancel_ = true;
    inReadback_.clear();
    stopWriters();
    throw std::runtime_error(e);
  };
  std::string writerError;
  {
    std::lock_guard<std::mutex> lock(mu_);
    writerError = writerError_;
  }
  if (!writerError.empty()) fail(writerError);
  pollFinished();
  if (!cancel_ && next_ < todo_.size()) {
    const int f = todo_[next_++];
    auto job = std::make_unique<FrameJob>();
    job->frame = f;
    job->look = frameLook(base_, s_, f);
    job->started = Clock::now();
    job->renderWidth = s_.width * s_.supersample;
    job->renderHeight = s_.height * s_.supersample;
    job->needLinear = hasExr_ || (hasDisplay_ && s_.transparent);
    job->needDisplay = hasDisplay_;
    if (s_.transparent) {  // black behind the scene; the surface pass's alpha is coverage
      job->look.setI(P::background_mode, 2);
      job->look.setV3(P::background_color, glm::vec3(0.0f));
    }
    try {
      advancePupilTo(f);
      renderer_.render(job->look, job->renderWidth, job->renderHeight);
      job->pupilMm = renderer_.pupilDiameterMm();
      if (hasExr_) job->aovOrder = aovs_;
      if (!s_.async) {
        if (job->needLinear) job->linear = renderer_.readLinear(job->look);
        if (job->needDisplay) job->display = renderer_.readDisplay();
        for (Aov a : job->aovOrder) job->aovs.emplace_back(a, renderer_.readAov(a, job->look));
        job->renderMs = msSince(job->started);
        const EncodedFrame e = encodeFrame(*job, enc_);
        FrameRecord r;
        r.frame = f;
        r.angleDeg = frameAngleDeg(s_, f);
        r.pupilMm = job->pupilMm;
        r.renderMs = job->renderMs;
        r.encodeMs = e.encodeMs;
        r.totalMs = msSince(job->started);
        r.files = e.files;
        finishRecord(e);
        records_.push_back(std::move(r));
        return true;
      }
      job->plan = planReadback(renderer_.targets(), job->needLinear, job->needDisplay, job->aovOrder);
      for (Aov a : job->plan.syncAovs) job->aovs.emplace_back(a, renderer_.readAov(a, job->look));  // stalls
      if (readback_->full()) collectOne();
      readback_->submit(f, job->plan.sources);
      job->renderMs = msSince(job->started);
      inReadback_.push_back(std::move(job));
    } catch (const std::exception& e) {
      fail("frame " + std::to_string(f) + ": " + e.what());
    }
    return true;
  }
  // Nothing more to start: finish what is in flight.
  try {
    while (readback_ && !inReadback_.empty()) collectOne();
  } catch (const std::exception& e) {
    fail(e.what());
  }
  stopWriters();
  readback_.reset();
  pollFinished();
  if (!writerError_.empty()) throw std::runtime_error(writerError_);
  return false;
}

std::string TurntableExporter::run(const std::atomic<bool>* cancelFlag,
                                   const std::function<void(const ExportProgress&)>& onProgress) {
  try {
    if (!checked_)
      if (auto e = checkOutputs(); !e.empty()) return e;
    if (!prepared_)
      if (auto e = prepare(); !e.empty()) return e;
    if (onProgress) onProgress(progress_);
    if (onProgress) onProgress_ = onProgress;
    for (;;) {
      if (cancelFlag && cancelFlag->load()) cancel();
      if (!step()) break;
    }
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

void TurntableExporter::writeManifest(const ManifestInfo& info) const {
  json j;
  j["format"] = "eyetooth-turntable";
  j["version"] = 1;
  j["status"] = info.status;
  // A partial range (a render-farm task) is one fragment of the sequence; `turntable --merge`
  // checks the fragments against each other and writes the whole manifest.
  j["kind"] = isPartialRange(s_) ? "fragment" : "sequence";
  if (!info.error.empty()) j["error"] = info.error;
  j["eyetooth_version"] = EYETOOTH_VERSION;
  j["gl"] = {{"vendor", info.glVendor}, {"renderer", info.glRenderer}, {"version", info.glVersion},
             {"platform", info.glPlatform}};
  // Paths and arguments that are not UTF-8 are stored as {"bytes": hex} (render/core/json_path.h).
  j["preset"] = {{"path", jsonFromPath<json>(info.presetPath)}, {"fnv1a64", info.presetHash}};
  j["look_fnv1a64"] = fnv1a64Hex(serializePreset(base_));
  j["pixel_settings_hash"] = pixelSettingsHash(base_, s_);
  j["command_line"] = jsonFromPaths<json>(info.commandLine);
  json st;
  st["turn"] = turnTargetName(s_.turn);
  st["angle_deg"] = s_.angleDeg;
  st["axis"] = std::string(1, s_.axis);
  st["direction"] = s_.clockwise ? "cw" : "ccw";
  st["frames"] = s_.frames;
  st["range"] = {s_.range.first, s_.range.last};
  st["size"] = {s_.width, s_.height};
  st["supersample"] = s_.supersample;
  st["filter"] = s_.supersample > 1 ? "blackman-harris 3px (colour), centre sample (data)" : "none";
  st["transparent"] = s_.transparent;
  st["outputs"] = jsonFromPaths<json>(s_.outputs);
  if (!s_.manifestPath.empty()) st["manifest"] = jsonFromPath<json>(s_.manifestPath);
  st["exr_compression"] = s_.compression;
  st["exr_channels"] = hasExr_ ? exrChannelNames(aovs_, s_.cryptomatte) : std::vector<std::string>{};
  st["aovs"] = s_.aovs;
  st["cryptomatte"] = s_.cryptomatte;
  st["pupil"] = pupilModeName(s_.pupil);
  st["fps"] = s_.fps;
  st["async"] = s_.async;
  st["writer_threads"] = s_.writerThreads;
  j["settings"] = st;
  j["look"] = json::parse(serializePreset(base_));
  std::vector<FrameRecord> recs = records_;
  std::sort(recs.begin(), recs.end(), [](const FrameRecord& a, const FrameRecord& b) { return a.frame < b.frame; });
  json frames = json::array();
  for (const FrameRecord& r : recs) {
    json fr = {{"frame", r.frame}, {"status", r.skipped ? "kept" : "written"}, {"angle_deg", r.angleDeg}, {"files", jsonFromPaths<json>(r.files)}};
    if (!r.skipped) {
      fr["pupil_mm"] = r.pupilMm;
      fr["render_ms"] = r.renderMs;
      fr["readback_ms"] = r.readMs;
      fr["encode_ms"] = r.encodeMs;
      fr["total_ms"] = r.totalMs;
    }
    frames.push_back(fr);
  }
  j["frames"] = frames;
  j["elapsed_s"] = progress_.elapsedS;
  writeFileAtomically(manifestPath(), j.dump(2, ' ', false, json::error_handler_t::replace) + "\n");
}

}  // namespace eyetooth
