#include "app/editor/bake_job.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <thread>

#include "app/editor/shader_warmup.h"
#include "app/editor/worker_priority.h"
#include "render/core/preset.h"
#include "render/core/shading_models.h"
#include "render/core/baked_maps.h"
#include "render/core/scene_parts.h"
#include "render/offline/bake_output.h"
#include "render/offline/light_stage.h"
#include "render/offline/ray_scene.h"

namespace eyetooth::editor {

namespace {

struct Worker {
  std::thread thread;
  std::atomic<bool> cancel{false}, done{false}, compiling{false};
  std::atomic<double> fraction{0.0}, raysPerSecond{0.0}, etaS{-1.0};
  std::mutex mutex;  // guards the strings below
  std::string currentPart, result, outputDir;
  bool error = false;
};

std::unique_ptr<Worker> g_worker;

// A bake's shader warm-up (bake_job.h): its stamp for the shaders of the baked parts, and the
// look the children draw, saved. "" for either when none is wanted: no first-start stamp (a
// hardware GL, --no-shader-warmup), warmed already, or a saved look that would not find this
// bake's folder (bakeKey hashes the mesh's path as written, and the save rebases relative ones).
struct BakeWarm {
  std::string stamp, preset, log;
};

BakeWarm prepareBakeWarm(Look look, const std::string& warmStamp, const SceneParts& scene,
                         const std::vector<int>& chosen, const std::string& bakeFolder) {
  std::vector<std::string> shaders;
  for (int i : chosen) shaders.push_back(shadingModelInfo(scene.parts[size_t(i)].model).name);
  std::sort(shaders.begin(), shaders.end());
  shaders.erase(std::unique(shaders.begin(), shaders.end()), shaders.end());
  std::string models;
  for (const std::string& m : shaders) models += (models.empty() ? "" : "+") + m;
  BakeWarm b;
  b.stamp = bakeWarmupStamp(warmStamp, models);
  std::error_code ec;
  if (b.stamp.empty() || std::filesystem::exists(b.stamp, ec)) return {};
  try {
    look.setI(P::bake_use, 1);
    b.preset = saveWarmupLook(b.stamp, "warm-bake-look.json", look);
    b.log = (std::filesystem::path(b.preset).parent_path() / "warm-bake.log").string();
    Look saved;
    loadPresetFile(b.preset, saved);
    if (bakeCachePath(saved) != bakeFolder) return {};
  } catch (const std::exception& e) {
    std::fprintf(stderr, "eyetooth: edit: warning: shader warm-up for the baked maps: %s\n", e.what());
    return {};
  }
  return b;
}

// Once the maps are written: `eyetooth warm` for the look with them (bake.use on), so that the
// viewport's first frames with them find their variants in Mesa's cache (shader_warmup.h). The
// scene picks the maps up as soon as the bake's manifest is there: w.compiling, set before the
// maps are written (run()), holds the viewport's frames until this returns. A cancel stops the
// children (no stamp).
void warmForBake(Worker& w, const BakeWarm& b, const std::string& glRenderer) {
  {
    std::lock_guard<std::mutex> lock(w.mutex);
    w.currentPart = "compiling shaders for the baked maps";
  }
  ShaderWarmup warm;
  // Any size that is not a power of two, as viewports are: the maps' variants do not depend on it.
  warm.start(warmupCommands(b.preset, 640, 360, glRenderer), b.stamp, b.log, warmupEnvironment());
  while (warm.poll() == ShaderWarmup::State::Running && !w.cancel) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  if (warm.state() == ShaderWarmup::State::Failed)
    std::fprintf(stderr, "eyetooth: edit: warning: shader warm-up for the baked maps: %s\n", warm.error().c_str());
}  // (a cancelled one's children killed here)

void run(Worker& w, Look look, std::vector<std::string> wanted, std::string warmStamp, std::string glRenderer) {
  lowerThisThreadsPriority();  // below the UI thread; the bake's row threads and Embree's inherit it
  const auto t0 = std::chrono::steady_clock::now();
  auto finish = [&](const std::string& msg, bool err) {
    std::lock_guard<std::mutex> lock(w.mutex);
    w.result = msg;
    w.error = err;
  };
  BakeWarm warm;
  try {
    char buf[160];
    {  // the bake; its scene, rays and maps freed before the warm-up
      SceneBuilder builder;
      const SceneParts& scene = builder.build(look);
      std::vector<int> chosen;
      if (auto e = chooseBakeParts(scene, wanted, chosen); !e.empty()) throw std::runtime_error("bake: " + e);
      const std::string out = bakeCachePath(look);
      if (out.empty()) throw std::runtime_error("bake: no cache folder (HOME or EYETOOTH_CACHE_DIR)");
      if (auto e = prepareBakeFolder(out); !e.empty()) throw std::runtime_error("bake: " + e);
      RayScene rays(scene);
      const LightStageSettings settings = LightStageSettings::fromLook(look);
      std::vector<LightStageMaps> maps;
      uint64_t totalRays = 0;
      for (size_t n = 0; n < chosen.size(); ++n) {
        {
          std::lock_guard<std::mutex> lock(w.mutex);
          w.currentPart = scene.parts[size_t(chosen[n])].name;
        }
        const auto tp = std::chrono::steady_clock::now();
        maps.push_back(bakePart(scene, rays, chosen[n], look, settings, [&](double f, uint64_t r) {
          const double all = (double(n) + f) / double(chosen.size());
          const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          const double elPart = std::chrono::duration<double>(std::chrono::steady_clock::now() - tp).count();
          w.fraction = all;
          w.raysPerSecond = elPart > 0 ? double(r) / elPart : 0.0;
          w.etaS = all > 0.01 ? el / all - el : -1.0;
        }, &w.cancel));
        totalRays += maps.back().rays;
      }
      const BakeRunInfo info = bakeRunInfo(
          look, scene, settings, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), totalRays);
      // The viewport holds its frames from before the maps can be seen until their warm-up ends.
      warm = prepareBakeWarm(look, warmStamp, scene, chosen, out);
      if (!warm.stamp.empty()) w.compiling = true;
      writeBake(out, maps, info);
      {
        std::lock_guard<std::mutex> lock(w.mutex);
        w.outputDir = out;
      }
      std::snprintf(buf, sizeof buf, "baked %zu part(s) in %.1f s (%.2f Mrays/s); bake.use shows them", maps.size(),
                    info.seconds, info.seconds > 0 ? double(totalRays) / info.seconds * 1e-6 : 0.0);
    }
    if (!warm.stamp.empty()) warmForBake(w, warm, glRenderer);
    finish(buf, false);
  } catch (const BakeCancelled&) {
    finish("bake cancelled; nothing was written", false);
  } catch (const std::exception& e) {
    finish(e.what(), true);
  }
  w.compiling = false;
  w.done = true;
}

}  // namespace

bool stepBakeJob(BakeJob& job, const Look& look) {
  // (A script's first action may ask before the viewport's first frame knows the warm-up.)
  if (job.start && !g_worker && job.warmKnown) {
    job.start = false;
    job.cancel = false;
    job.running = true;
    job.status = "baking...";
    job.statusIsError = false;
    job.fraction = 0.0;
    g_worker = std::make_unique<Worker>();
    Worker* w = g_worker.get();
    w->thread = std::thread([w, look, parts = job.parts, stamp = job.warmStamp, gl = job.glRenderer]() {
      run(*w, look, parts, stamp, gl);
    });
  }
  if (job.warmKnown) job.start = false;
  if (!g_worker) {
    job.running = false;
    return false;
  }
  if (job.cancel) g_worker->cancel = true;
  job.fraction = g_worker->fraction;
  job.raysPerSecond = g_worker->raysPerSecond;
  job.etaS = g_worker->etaS;
  {
    std::lock_guard<std::mutex> lock(g_worker->mutex);
    job.currentPart = g_worker->currentPart;
  }
  if (g_worker->done) {
    g_worker->thread.join();
    std::lock_guard<std::mutex> lock(g_worker->mutex);
    job.status = g_worker->result;
    job.statusIsError = g_worker->error;
    job.outputDir = g_worker->outputDir;
    job.running = false;
    job.cancel = false;
    g_worker.reset();
    return true;
  }
  return false;
}

bool bakeCompilingShaders() { return g_worker && g_worker->compiling; }

void stopBakeJob() {
  if (!g_worker) return;
  g_worker->cancel = true;
  if (g_worker->thread.joinable()) g_worker->thread.join();
  g_worker.reset();
}

}  // namespace eyetooth::editor
