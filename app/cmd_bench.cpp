// eyetooth bench: what a turntable frame costs. Prints JSON to stdout:
//   render-only ms/frame (render + glFinish), full export ms/frame through the synchronous
//   path (read back, encode and write before the next render) and through the asynchronous
//   one (PBO ring + writer threads), plus the one-off costs of the first frame.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "render/core/mesh_import.h"

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/export/turntable_exporter.h"
#include "app/timing.h"
#include "app/look_args.h"
#include "render/core/atomic_file.h"
#include "render/gl/gl_context.h"
#include "render/gl/shader_program.h"

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

namespace eyetooth {

namespace {

using Clock = SteadyClock;

}  // namespace

int cmdBench(const std::vector<std::string>& argv) {
  std::vector<cli::OptionSpec> specs = {
      {"size", "WxH", "Frame size (default 480x270)"},
      {"frames", "N", "Frames per measurement (default 6; three measurements run)"},
      {"supersample", "S", "Supersampling 1..4 (default 1)"},
      {"keep", "DIR", "Write the benchmark's frames into DIR (an existing folder) and keep them"},
      {"help", "", "Show this help"},
  };
  for (auto& s : lookOptionSpecs()) specs.push_back(s);
  cli::ParsedArgs args;
  auto usage = [](const std::string& e) {
    printError("bench: " + e);
    return kExitUsage;
  };
  if (auto e = cli::parseArgs(specs, argv, args); !e.empty()) return usage(e);
  if (args.has("help")) {
    std::printf("usage: eyetooth bench [--size WxH] [--frames N] [--preset FILE] [--set NAME=VALUE]...\n\n"
                "Measures render-only versus full turntable export time per frame (EXR + PNG), with and\n"
                "without asynchronous readback, and prints JSON. About 10 s with the defaults on llvmpipe.\n\n"
                "options:\n%s",
                cli::formatOptions(specs).c_str());
    return kExitOk;
  }
  TurntableSettings s;
  if (auto e = cli::parseSize(args.get("size", "480x270"), kMaxImageDim, s.width, s.height); !e.empty())
    return usage(e);
  s.frames = 6;
  if (args.has("frames"))
    if (auto e = parseFrameCount(args.get("frames"), s.frames); !e.empty()) return usage(e);
  if (s.frames > 10000) return usage("--frames: at most 10000 for a benchmark");
  s.range = {1, s.frames};
  if (args.has("supersample")) {
    const std::string v = args.get("supersample");
    if (v.size() != 1 || v[0] < '1' || v[0] > '4') return usage("--supersample '" + v + "' is not one of 1, 2, 3, 4");
    s.supersample = v[0] - '0';
  }
  s.overwrite = true;
  Look look;
  if (auto e = lookFromArgs(args, look); !e.empty()) return usage(e);
  HeadlessOptions gl;
  if (args.has("gl") && !parseHeadlessPlatform(args.get("gl"), gl.platform))
    return usage("--gl '" + args.get("gl") + "' is not one of auto, device, surfaceless");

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
    const int rw = s.width * s.supersample, rh = s.height * s.supersample;

    // First frame: shader compilation, environment prefilter, eye textures (cached on disk).
    auto t = Clock::now();
    renderer.updatePupil(look, -1.0);
    renderer.render(look, rw, rh);
    glFinish();
    const double firstMs = msSince(t);

    t = Clock::now();
    for (int f = 1; f <= s.frames; ++f) {
      const Look l = frameLook(look, s, f);
      renderer.updatePupil(l, -1.0);
      renderer.render(l, rw, rh);
      glFinish();
    }
    const double renderMs = msSince(t) / s.frames;

    json exports = json::object();
    std::vector<std::vector<std::string>> files;
    for (bool async : {false, true}) {
      TurntableSettings e = s;
      e.async = async;
      const std::string tag = async ? "async" : "sync";
      e.outputs = {(fs::path(dir) / (tag + "_####.exr")).string(), (fs::path(dir) / (tag + "_####.png")).string()};
      TurntableExporter ex(renderer, look, e);
      t = Clock::now();
      if (auto err = ex.run(nullptr, nullptr); !err.empty()) throw std::runtime_error(err);
      const double ms = msSince(t) / s.frames;
      double enc = 0, rend = 0;
      for (auto& r : ex.records()) {
        enc += r.encodeMs;
        rend += r.renderMs + r.readMs;
      }
      exports[tag] = {{"ms_per_frame", ms},
                      {"main_thread_ms_per_frame", rend / s.frames},
                      {"encode_ms_per_frame", enc / s.frames},
                      {"overhead_vs_render", ms / renderMs}};
      std::vector<std::string> fl;
      for (auto& r : ex.records())
        for (auto& f : r.files) fl.push_back(f);
      std::sort(fl.begin(), fl.end());  // records come in completion order; names differ only by tag
      files.push_back(fl);
    }
    bool identical = files[0].size() == files[1].size();
    for (size_t i = 0; identical && i < files[0].size(); ++i) identical = readFile(files[0][i]) == readFile(files[1][i]);

    // Heads (issue 10's targets: the ICT head with its blendshapes ready on the GPU < 0.5 s warm;
    // a 1M-triangle OBJ < 3 s). Warm: the second of two loads, so the file is in the OS cache.
    json mesh;
    {
      double headMs = 0;
      for (int k = 0; k < 2; ++k) {
        Renderer fresh(shaders);
        t = Clock::now();
        fresh.sceneParts(Look());  // import, blendshapes, eye fit, GPU upload
        glFinish();
        headMs = msSince(t);
      }
      mesh["ict_head_ready_on_gpu_ms"] = headMs;
      const std::string obj = (fs::path(dir) / "bench_1m.obj").string();
      writeBenchmarkObj(obj, 1004000);  // the poles' degenerate triangles are dropped: >= 1M remain
      t = Clock::now();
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
    j["size"] = {s.width, s.height};
    j["supersample"] = s.supersample;
    j["frames"] = s.frames;
    j["outputs"] = "EXR (beauty + " + std::to_string(renderer.availableAovs().size()) + " AOV layers, zip) + PNG";
    j["first_frame_ms"] = firstMs;
    const EnvironmentGpu& env = renderer.environment();
    if (env.valid()) {
      const EnvironmentTiming& et = env.timing();
      j["environment_prefilter_ms"] = {{"total", et.totalMs()}, {"upload", et.uploadMs}, {"cube", et.cubeMs},
                                       {"diffuse", et.diffuseMs}, {"specular", et.specularMs}};
    }
    j["render_only_ms_per_frame"] = renderMs;
    j["export"] = exports;
    j["sync_and_async_files_identical"] = identical;
    j["mesh"] = mesh;
    j["total_s"] = msSince(tStart) / 1000.0;
    std::printf("%s\n", j.dump(2).c_str());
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
