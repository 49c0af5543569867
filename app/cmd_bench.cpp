// eyetooth bench: what every pass and every user-visible operation costs (issue 14).
// Per size: GL timer-query times per pass, the whole frame (wall clock, render + glFinish),
// the baseline shader's frame, the editor's interaction frame, one still end to end (the
// `eyetooth render` process, warm caches), a turntable frame exported versus rendered only,
// and the supersampled still. Once: environment prefilter, texture generation, mesh load.
// A table on stdout, or JSON with --json. docs/PERFORMANCE.md explains the numbers.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <thread>
#include <nlohmann/json.hpp>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/export/turntable_exporter.h"
#include "app/look_args.h"
#include "app/shared_options.h"
#include "app/timing.h"
#include "render/core/atomic_file.h"
#include "render/core/environment.h"
#include "render/core/eye_textures.h"
#include "render/core/interaction.h"
#include "render/core/mesh_import.h"
#include "render/core/preset.h"
#include "render/core/scene_parts.h"
#include "render/gl/gl_context.h"
#include "render/gl/pass_timer.h"
#include "render/gl/shader_program.h"
#include "render/offline/light_stage.h"
#include "render/offline/ray_scene.h"

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

namespace eyetooth {

namespace {

using Clock = SteadyClock;

// The passes in frame order: the table's rows and the JSON's passes_ms keys.
const char* const kPasses[] = {"shadow", "shadow_mask", "surface", "background", "ao", "blur", "composite", "tonemap", "readback"};

struct SizeResult {
  int width = 0, height = 0;
  std::vector<std::pair<std::string, double>> passesMs;      // GL timer queries per pass (readback: CPU clock)
  std::vector<std::pair<std::string, double>> passesWallMs;  // glFinish at each boundary + CPU clock
  // The surface pass by material shader ("skin", "eye", ...; "other": clears and state), from
  // the clocked passes: their sum is passesWallMs' "surface".
  std::vector<std::pair<std::string, double>> surfaceByShaderMs;
  double fullMs = 0, fullReusedShadowsMs = 0, baselineMs = 0, interactiveMs = 0, stillTotalMs = 0;
  double renderOnlyMs = 0, exportMs = 0, exportSyncMs = 0;
  double supersampleMs = 0;  // render --supersample 2, end to end
  int interactiveDivisor = 0;  // the interaction frame's settled divisor per axis
};

// Mean wall time of `frames` renders (each finished with glFinish), after one warm-up.
template <typename F>
double meanWallMs(int frames, F&& renderOne) {
  renderOne(0);
  glFinish();
  const auto t = Clock::now();
  for (int f = 1; f <= frames; ++f) {
    renderOne(f);
    glFinish();
  }
  return msSince(t) / frames;
}

// Runs this executable with `args` (no shell); the wall time in ms, or -1 when it failed.
double timeSelf(const std::vector<std::string>& args) {
  std::vector<char*> av;
  std::string self = fs::read_symlink("/proc/self/exe").string();
  av.push_back(self.data());
  std::vector<std::string> copy = args;
  for (auto& a : copy) av.push_back(a.data());
  av.push_back(nullptr);
  const auto t = Clock::now();
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    const int devnull = open("/dev/null", O_WRONLY);
    if (devnull >= 0) dup2(devnull, STDOUT_FILENO);
    execv(self.c_str(), av.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  const double ms = msSince(t);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? ms : -1;
}

std::string sizeName(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

void printTable(const json& j, const std::vector<SizeResult>& sizes) {
  std::printf("eyetooth bench on %s (%s), %d frames per measurement\n\n", j["gl"]["renderer"].get<std::string>().c_str(),
              j["gl"]["platform"].get<std::string>().c_str(), j["frames"].get<int>());
  auto passTable = [&](const char* title, auto member) {
    std::printf("%-34s", title);
    for (const auto& s : sizes) std::printf("%12s", sizeName(s.width, s.height).c_str());
    std::printf("\n");
    for (const char* p : kPasses) {
      std::printf("  %-32s", p);
      for (const auto& s : sizes) {
        double ms = 0;
        for (const auto& [name, v] : s.*member)
          if (name == p) ms = v;
        std::printf("%12.1f", ms);
      }
      std::printf("\n");
    }
  };
  passTable("ms per pass, GL timer queries", &SizeResult::passesMs);
  passTable("ms per pass, glFinish + clock", &SizeResult::passesWallMs);
  // The surface pass by material shader (clocked), every shader any size drew.
  std::vector<std::string> shaders;
  for (const auto& s : sizes)
    for (const auto& [name, ms] : s.surfaceByShaderMs)
      if (std::find(shaders.begin(), shaders.end(), name) == shaders.end()) shaders.push_back(name);
  std::printf("%-34s\n", "surface pass by shader, clocked");
  for (const std::string& name : shaders) {
    std::printf("  %-32s", name.c_str());
    for (const auto& s : sizes) {
      double ms = 0;
      for (const auto& [n, v] : s.surfaceByShaderMs)
        if (n == name) ms = v;
      std::printf("%12.1f", ms);
    }
    std::printf("\n");
  }
  const bool frameOnly = j["frame_only"].get<bool>();
  auto row = [&](const char* label, auto value, const char* fmt = "%12.1f") {
    std::printf("%-34s", label);
    for (const auto& s : sizes) std::printf(fmt, double(value(s)));
    std::printf("\n");
  };
  row("full frame (wall, render+finish)", [](const SizeResult& s) { return s.fullMs; });
  row("full frame, shadow maps reused", [](const SizeResult& s) { return s.fullReusedShadowsMs; });
  row("baseline shader frame", [](const SizeResult& s) { return s.baselineMs; });
  row("full / baseline", [](const SizeResult& s) { return s.fullMs / s.baselineMs; }, "%12.2f");
  row("interaction frame (editor)", [](const SizeResult& s) { return s.interactiveMs; });
  row("  its divisor per axis", [](const SizeResult& s) { return s.interactiveDivisor; }, "%12.0f");
  if (frameOnly) {
    std::printf("total %.1f s\n", j["total_s"].get<double>());
    return;
  }
  row("still end to end (render cmd)", [](const SizeResult& s) { return s.stillTotalMs; });
  row("still --supersample 2, e2e", [](const SizeResult& s) { return s.supersampleMs; });
  row("turntable render only / frame", [](const SizeResult& s) { return s.renderOnlyMs; });
  row("turntable EXR+PNG export / frame", [](const SizeResult& s) { return s.exportMs; });
  row("export / render", [](const SizeResult& s) { return s.exportMs / s.renderOnlyMs; }, "%12.2f");
  row("export (sync writes) / render", [](const SizeResult& s) { return s.exportSyncMs / s.renderOnlyMs; }, "%12.2f");
  const json& env = j["environment_prefilter_ms"];
  std::printf("\nenvironment prefilter: %.0f ms uncached, %.0f ms from the disk cache\n", env["uncached"].get<double>(),
              env["cached"].get<double>());
  const json& tex = j["texture_generation_ms"];
  std::printf("texture generation (%d px): iris %.0f ms, sclera %.0f ms\n", tex["size"].get<int>(),
              tex["iris"].get<double>(), tex["sclera"].get<double>());
  std::printf("mesh load (ICT head ready on the GPU, warm): %.0f ms\n", j["mesh"]["ict_head_ready_on_gpu_ms"].get<double>());
  const json& bk = j["bake"];
  std::printf("Virtual Light Stage bake (M_Face, %d texels, %d paths): %.2f s, %.2f Mrays/s on %d threads\n",
              bk["size"].get<int>(), bk["samples"].get<int>(), bk["seconds"].get<double>(),
              bk["rays_per_second"].get<double>() * 1e-6, bk["threads"].get<int>());
  std::printf("total %.1f s\n", j["total_s"].get<double>());
}

}  // namespace

int cmdBench(const std::vector<std::string>& argv) {
  const std::vector<cli::OptionSpec> specs = cli::join({
      cli::group("Measure", {
          {"sizes", "LIST", "Comma-separated sizes (default 640x360,1280x720,1920x1080)"},
          {"frames", "N", "Frames per measurement, 1..1000 (default 3)"},
          {"frame-only", "", "Only the frame: its passes (and the surface pass by shader), the full and baseline "
                             "frames and the interaction frame; no stills, turntables or one-off costs (seconds "
                             "instead of minutes, for shader work)"},
      }),
      cli::group("Output", {
          {"json", "", "Print JSON instead of the table"},
          {"keep", "DIR", "Write the benchmark's files into DIR (an existing folder) and keep them"},
      }),
      lookOptionSpecs(),
  });
  cli::ParsedArgs args;
  auto usage = [](const std::string& e) {
    printError("bench: " + e);
    return kExitUsage;
  };
  if (auto e = cli::parseArgs(specs, argv, args); !e.empty()) return usage(e);
  if (args.has("help")) {
    std::printf("usage: eyetooth bench [--sizes WxH,...] [--frames N] [--frame-only] [--json] [-p FILE] [--set NAME=VALUE]...\n\n"
                "Measures every pass (GL timer queries), the whole frame against a baseline shader, the editor's\n"
                "interaction frame, a still end to end, a turntable frame exported versus rendered, and the one-off\n"
                "costs (environment prefilter, texture generation, mesh load). About 2 minutes with the defaults on\n"
                "llvmpipe; docs/PERFORMANCE.md.\n\n%s",
                cli::formatOptions(specs).c_str());
    return kExitOk;
  }
  std::vector<std::pair<int, int>> sizes;
  {
    const std::string list = args.get("sizes", "640x360,1280x720,1920x1080");
    size_t start = 0;
    while (start <= list.size()) {
      const size_t comma = std::min(list.find(',', start), list.size());
      int w = 0, h = 0;
      if (auto e = cli::parseSize(list.substr(start, comma - start), kMaxImageDim, w, h); !e.empty())
        return usage("--sizes: " + e);
      sizes.emplace_back(w, h);
      start = comma + 1;
    }
  }
  int frames = 3;
  if (args.has("frames"))
    if (auto e = cli::parseInteger("frames", args.get("frames"), 1, 1000, frames); !e.empty()) return usage(e);
  const bool frameOnly = args.has("frame-only");
  Look look;
  if (auto e = lookFromArgs(args, look); !e.empty()) return usage(e);
  HeadlessOptions gl;
  if (auto e = glFromArgs(args, gl); !e.empty()) return usage(e);

  std::string dir = args.get("keep");
  const bool keep = !dir.empty();
  if (keep && !fs::is_directory(dir)) return usage("--keep '" + dir + "': not an existing folder");
  if (!keep) {
    std::string t = (fs::temp_directory_path() / "eyetooth-bench-XXXXXX").string();
    if (!mkdtemp(t.data())) return usage("cannot create a temporary folder");
    dir = t;
  }
  int rc = kExitOk;
  try {
    const auto tStart = Clock::now();
    auto context = createHeadlessContext(gl);
    const GlInfo gi = queryGlInfo();
    ShaderLibrary shaders(ShaderSources::fromEnvironment());
    Renderer renderer(shaders);
    const std::string preset = (fs::path(dir) / "bench-look.json").string();
    savePresetFile(preset, look);  // the still's subprocess renders exactly this look
    // The scene's file imported as the editor imports it: with a big mesh's preview triangles,
    // which its interaction frames draw (the other frames draw the full lists either way).
    if (SceneAssetRequest req = sceneAssetRequest(look); !req.key.empty()) {
      req.previews = true;
      renderer.adoptSceneAsset(loadSceneAsset(req));
    }
    renderer.updatePupil(look, -1.0);

    std::vector<SizeResult> results;
    for (const auto& [w, h] : sizes) {
      SizeResult r;
      r.width = w;
      r.height = h;
      // The whole frame, and per pass in the same frames.
      renderer.setOptions({});
      renderer.render(look, w, h);  // targets, shaders, environment, textures
      glFinish();
      // Per pass, through each kind of timer (render/gl/pass_timer.h).
      auto measurePasses = [&](PassTimer& timer) {
        RenderOptions o;
        o.timer = &timer;
        renderer.setOptions(o);
        std::vector<std::pair<std::string, double>> sum;
        double readbackMs = 0;
        for (int f = 0; f < frames; ++f) {
          renderer.invalidateShadows();  // a still or a turning model redraws them
          renderer.render(look, w, h);
          for (const auto& [name, ms] : timer.results()) {
            auto it = std::find_if(sum.begin(), sum.end(), [&](auto& p) { return p.first == name; });
            if (it == sum.end()) sum.emplace_back(name, ms);
            else it->second += ms;
          }
          const auto t = Clock::now();
          const Image lin = renderer.readLinear(look);
          const Image disp = renderer.readDisplay();
          readbackMs += msSince(t);  // synchronous reads: the CPU clock
        }
        // The surface pass times each draw as "surface.<shader>" (render/gl/pass_surface.h):
        // "surface" is their sum, the split goes to `byShader`.
        std::vector<std::pair<std::string, double>> mean, byShader;
        for (auto& [name, ms] : sum) {
          if (name.rfind("surface", 0) != 0) {
            mean.emplace_back(name, ms / frames);
            continue;
          }
          auto total = std::find_if(mean.begin(), mean.end(), [](auto& p) { return p.first == "surface"; });
          if (total == mean.end()) total = mean.insert(mean.end(), {"surface", 0.0});
          total->second += ms / frames;
          byShader.emplace_back(name == "surface" ? "other" : name.substr(8), ms / frames);
        }
        mean.emplace_back("readback", readbackMs / frames);
        return std::make_pair(mean, byShader);
      };
      PassTimer queries(PassTimer::Mode::GpuQueries), clocked(PassTimer::Mode::FinishAndClock);
      r.passesMs = measurePasses(queries).first;
      std::tie(r.passesWallMs, r.surfaceByShaderMs) = measurePasses(clocked);
      renderer.setOptions({});
      r.fullMs = meanWallMs(frames, [&](int) {
        renderer.invalidateShadows();
        renderer.render(look, w, h);
      });
      // The same frame when the shadow maps still hold (a camera move, a material edit).
      r.fullReusedShadowsMs = meanWallMs(frames, [&](int) { renderer.render(look, w, h); });
      renderer.setOptions({true, nullptr});
      r.baselineMs = meanWallMs(frames, [&](int) { renderer.render(look, w, h); });
      renderer.setOptions({});
      // The editor's frame while a slider or the camera moves (render/core/interaction.h).
      // Its size adapts to the measured frames (InteractionScale), as in the editor but by the
      // render alone (the editor adds its window's drawing): a few frames settle it, then it
      // is measured at the settled size.
      const Look moving = interactionLook(look);
      auto interactionRender = [&](int f, const InteractionFrame& ia) {
        Look l = moving;
        l.setF(P::camera_fov, look.f(P::camera_fov) + 0.01f * float(f));  // a moving camera
        renderer.render(l, ia.width, ia.height);
      };
      InteractionScale scale;
      renderer.setPreviewGeometry(true);  // big meshes' preview triangles, as the editor's
      for (int f = 0; f < 2 * (kInteractionMaxDivisor - kInteractionMinDivisor) + 2; ++f) {
        const auto t = Clock::now();
        interactionRender(f, scale.frame(w, h));
        glFinish();
        scale.record(msSince(t));
      }
      const InteractionFrame ia = scale.frame(w, h);
      r.interactiveDivisor = ia.divisor;
      r.interactiveMs = meanWallMs(frames, [&](int f) { interactionRender(f, ia); });
      renderer.setPreviewGeometry(false);
      if (frameOnly) {
        results.push_back(r);
        continue;
      }

      // A turntable frame: rendered only, then exported (EXR with AOVs + PNG), both orders.
      TurntableSettings s;
      s.width = w;
      s.height = h;
      s.frames = frames;
      s.range = {1, frames};
      s.overwrite = true;
      r.renderOnlyMs = meanWallMs(frames, [&](int f) {
        const Look l = frameLook(look, s, std::max(f, 1));
        renderer.updatePupil(l, -1.0);
        renderer.render(l, w, h);
      });
      // A steady frame of a turntable, as a long one runs: the export of 2N frames less that
      // of N, over N (the pipeline's start and its last frames' encode, which nothing overlaps,
      // cancel out; scripts/blender-eevee-bench.sh measures EEVEE and eyetooth the same way).
      for (bool async : {false, true}) {
        double ms[2] = {0.0, 0.0};
        for (int k = 1; k <= 2; ++k) {
          TurntableSettings e = s;
          e.async = async;
          e.frames = k * frames;
          e.range = {1, k * frames};
          const std::string tag = sizeName(w, h) + (async ? "_async" : "_sync") + std::to_string(k);
          e.outputs = {(fs::path(dir) / (tag + "_####.exr")).string(), (fs::path(dir) / (tag + "_####.png")).string()};
          TurntableExporter ex(renderer, look, e);
          const auto t = Clock::now();
          if (auto err = ex.run(nullptr, nullptr); !err.empty()) throw std::runtime_error(err);
          ms[k - 1] = msSince(t);
        }
        (async ? r.exportMs : r.exportSyncMs) = std::max(ms[1] - ms[0], 0.0) / frames;
      }
      renderer.updatePupil(look, -1.0);

      // One still end to end, as a user runs it: the first run warms the caches.
      const std::string still = (fs::path(dir) / ("still_" + sizeName(w, h) + ".png")).string();
      const std::vector<std::string> stillArgs = {"render", "--preset", preset, "--size", sizeName(w, h), "--out", still};
      timeSelf(stillArgs);
      r.stillTotalMs = timeSelf(stillArgs);
      std::vector<std::string> ss = stillArgs;
      ss.insert(ss.end(), {"--supersample", "2"});
      r.supersampleMs = timeSelf(ss);
      results.push_back(r);
    }

    // Environment prefilter: the built-in studio uncached (GPU) and from the disk cache.
    json envJ, texJ, mesh;
    if (!frameOnly) {
      const EnvironmentMap studio = makeStudioEnvironment();
      EnvironmentGpu fresh;
      {  // an empty cache folder, so this one is computed
        const char* old = std::getenv("EYETOOTH_CACHE_DIR");
        const std::string saved = old ? old : "";
        setenv("EYETOOTH_CACHE_DIR", (fs::path(dir) / "empty-cache").c_str(), 1);
        fresh.upload(shaders, studio);
        if (old) setenv("EYETOOTH_CACHE_DIR", saved.c_str(), 1);
        else unsetenv("EYETOOTH_CACHE_DIR");
      }
      envJ["uncached"] = fresh.timing().totalMs();
      envJ["uncached_steps"] = {{"upload", fresh.timing().uploadMs}, {"cube", fresh.timing().cubeMs},
                                {"diffuse", fresh.timing().diffuseMs}, {"specular", fresh.timing().specularMs}};
      EnvironmentGpu cached;
      const auto t = Clock::now();
      cached.update(shaders, look);  // the look's environment through the cache (warm after the stills)
      glFinish();
      envJ["cached"] = msSince(t);
    }
    // Texture generation: the eye's iris and sclera at the look's size, uncached.
    if (!frameOnly) {
      const int size = look.i(P::eye_texture_size);
      auto t = Clock::now();
      generateIrisTexture({IrisColor(look.i(P::iris_color)), uint32_t(look.i(P::iris_seed)), size});
      texJ["iris"] = msSince(t);
      t = Clock::now();
      generateScleraTexture({uint32_t(look.i(P::sclera_seed)), look.f(P::sclera_vascularity), size});
      texJ["sclera"] = msSince(t);
      texJ["size"] = size;
    }
    // Mesh load: the ICT head with its blendshapes ready on the GPU, warm (the second of two
    // loads, so the file is in the OS cache).
    if (!frameOnly) {
      double headMs = 0;
      for (int k = 0; k < 2; ++k) {
        Renderer fresh(shaders);
        const auto t = Clock::now();
        fresh.sceneParts(Look());
        glFinish();
        headMs = msSince(t);
      }
      mesh["ict_head_ready_on_gpu_ms"] = headMs;
      // Issue 10's target: a 1M-triangle OBJ imported in < 3 s.
      const std::string obj = (fs::path(dir) / "bench_1m.obj").string();
      writeBenchmarkObj(obj, 1004000);  // the poles' degenerate triangles are dropped: >= 1M remain
      const auto t = Clock::now();
      const ImportedAsset big = importMesh(obj);
      mesh["obj_1m_triangles_import_ms"] = msSince(t);
      size_t tris = 0;
      for (const auto& p : big.parts) tris += p.mesh.indices.size() / 3;
      mesh["obj_1m_triangles"] = tris;
      fs::remove(obj);
    }

    json j;
    j["gl"] = {{"vendor", gi.vendor}, {"renderer", gi.renderer}, {"version", gi.version},
               {"platform", context->platform()}};
    j["frames"] = frames;
    j["frame_only"] = frameOnly;
    json sj = json::array();
    for (const SizeResult& r : results) {
      json passes = json::object(), passesWall = json::object();
      for (const auto& [name, ms] : r.passesMs) passes[name] = ms;
      for (const auto& [name, ms] : r.passesWallMs) passesWall[name] = ms;
      json byShader = json::object();
      for (const auto& [name, ms] : r.surfaceByShaderMs) byShader[name] = ms;
      json sz = {{"width", r.width},
                 {"height", r.height},
                 {"passes_ms", passes},
                 {"passes_wall_ms", passesWall},
                 {"surface_by_shader_ms", byShader},
                 {"full_ms", r.fullMs},
                 {"full_reused_shadows_ms", r.fullReusedShadowsMs},
                 {"baseline_ms", r.baselineMs},
                 {"full_over_baseline", r.fullMs / r.baselineMs},
                 {"interactive_ms", r.interactiveMs},
                 {"interactive_divisor", r.interactiveDivisor}};
      if (!frameOnly) {
        sz["still_total_ms"] = r.stillTotalMs;
        sz["still_supersample2_total_ms"] = r.supersampleMs;
        sz["render_only_ms"] = r.renderOnlyMs;
        sz["export_ms"] = r.exportMs;
        sz["export_over_render"] = r.exportMs / r.renderOnlyMs;
        sz["export_sync_over_render"] = r.exportSyncMs / r.renderOnlyMs;
      }
      sj.push_back(sz);
    }
    j["sizes"] = sj;
    if (!frameOnly) {
      j["environment_prefilter_ms"] = envJ;
      j["texture_generation_ms"] = texJ;
      j["mesh"] = mesh;
    }
    if (!frameOnly) {
      // The offline renderer's speed (docs/VIRTUAL_LIGHT_STAGE.md): the default head's face baked
      // small, nothing written. Rays per second is the figure to compare between machines.
      Look bl;
      LightStageSettings st = LightStageSettings::fromLook(bl);
      st.size = 128;
      st.samples = 16;
      SceneBuilder sb;
      const SceneParts& sp = sb.build(bl);
      RayScene rays(sp);
      int face = 0;
      for (size_t i = 0; i < sp.parts.size(); ++i)
        if (sp.parts[i].name == "M_Face") face = int(i);
      const LightStageMaps m = bakePart(sp, rays, face, bl, st);
      j["bake"] = {{"part", m.part}, {"size", st.size}, {"samples", st.samples}, {"rays", m.rays},
                   {"seconds", m.seconds}, {"rays_per_second", m.seconds > 0 ? double(m.rays) / m.seconds : 0.0},
                   {"threads", st.threadCount()}};
    }
    j["total_s"] = msSince(tStart) / 1000.0;
    if (args.has("json")) std::printf("%s\n", j.dump(2).c_str());
    else printTable(j, results);
  } catch (const std::exception& e) {
    printError(std::string("bench: ") + e.what());
    rc = kExitFailure;
  }
  if (!keep) {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  return rc;
}

}  // namespace eyetooth
