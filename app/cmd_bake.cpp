// eyetooth bake: the Virtual Light Stage (spec section 2) from the command line — hybrid normal
// maps of chosen parts baked offline on the CPU (render/offline/light_stage.h), written as EXR
// plus bake.json into --out, or into the bake cache where the renderer picks them up.
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <set>
#include <thread>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/timing.h"
#include "app/look_args.h"
#include "app/shared_options.h"
#include "render/core/baked_maps.h"
#include "render/core/params.h"
#include "render/core/preset.h"
#include "render/core/scene_parts.h"
#include "render/offline/bake_output.h"
#include "render/offline/light_stage.h"
#include "render/offline/ray_scene.h"
#include "render/offline/uv_raster.h"

namespace eyetooth {

namespace {

std::atomic<bool> g_bakeCancel{false};

void onSignal(int sig) {
  if (g_bakeCancel.load()) {
    signal(sig, SIG_DFL);
    raise(sig);
    return;
  }
  g_bakeCancel = true;
}

const char* kUsage =
    "usage: eyetooth bake [--mesh FILE | -p FILE] [--part NAME|MODEL ...] [-o DIR]\n"
    "                     [-s N] [--samples N] [--seed S] [--set bake.X=V ...]\n\n"
    "Bakes hybrid normal maps with the Virtual Light Stage (spec section 2): each part is rendered\n"
    "offline in its own UV layout under the light stage's gradient illumination, with occlusion,\n"
    "interreflection and subsurface scattering from measured tissue optics, and the per-channel\n"
    "diffuse normals are computed as from photographs (Ma et al. 2007). Writes, per part,\n"
    "PART.normal_diffuse_{r,g,b}.exr, PART.normal_specular.exr, PART.uniform.exr and bake.json.\n"
    "Without --out the bake goes to the cache, where render, turntable and the editor use it\n"
    "(bake.use). Parts default to every skin part. docs/VIRTUAL_LIGHT_STAGE.md\n\n";

std::vector<cli::OptionSpec> specs() {
  return cli::join({
      cli::group("Parts", {
          {"part", "NAME|MODEL", "A part by name, or every part of a shading model (skin, teeth, gums, ...)", true},
          {"list", "", "List the scene's parts and whether they can be baked, then exit"},
      }),
      cli::group("Output", {
          {"out", "DIR", "Output folder (created like Blender does); default: the bake cache"},
          {"format", "exr|png", "Normal maps as half-float EXR (default) or 8-bit PNG"},
          {"no-uniform", "", "Do not write the uniform-light images"},
          {"bench", "", "Bake without writing and print JSON: rays, seconds, rays per second per part"},
      }),
      cli::group("Quality", {
          {"size", "N", "Map size in texels (bake.size, default 1024)"},
          {"samples", "N", "Paths per texel (bake.samples, default 64): the quality knob"},
          {"seed", "S", "Random seed (bake.seed); the same seed gives the same maps bit for bit"},
      }),
      {presetOption(), meshOption(), setOption()},
      {threadsOption(), quietOption()},
  });
}

}  // namespace

int cmdBake(const std::vector<std::string>& args) {
  cli::ParsedArgs a;
  if (auto e = cli::parseArgs(specs(), args, a); !e.empty()) {
    printError("bake: " + e);
    return kExitUsage;
  }
  if (a.has("help")) {
    std::printf("%s%s", kUsage, cli::formatOptions(specs()).c_str());
    return kExitOk;
  }
  Look look;
  if (auto e = lookFromArgs(a, look); !e.empty()) {
    printError("bake: " + e);
    return kExitUsage;
  }
  for (const char* opt : {"size", "samples", "seed"})
    if (a.has(opt))
      if (auto e = applyOverride(std::string("bake.") + opt + "=" + a.get(opt), look); !e.empty()) {
        printError("bake: --" + std::string(opt) + ": " + e);
        return kExitUsage;
      }
  int threads = 0;
  if (auto e = threadsFromArgs(a, threads); !e.empty()) {
    printError("bake: " + e);
    return kExitUsage;
  }
  const std::string format = a.get("format", "exr");
  if (format != "exr" && format != "png") {
    printError("bake: --format '" + format + "': expected exr or png");
    return kExitUsage;
  }
  const bool quiet = a.has("quiet");
  const bool tty = isatty(2) != 0;
  // The bake captures the look's pose (its blendshapes): the mouth's occlusion depends on it.
  
  try {
    SceneBuilder builder;
    const SceneParts& scene = builder.build(look);
    if (a.has("list")) {
      for (const ScenePart& p : scene.parts)
        std::printf("%-20s %-14s %s\n", p.name.c_str(), shadingModelInfo(p.model).name,
                    p.eye >= 0 ? "bakeable (the eye's iris, polar layout)"
                    : !p.mesh  ? "no mesh"
                    : !uvLayoutProblem(*p.mesh).empty() ? "cannot be baked: no usable UVs"
                                                                : findTextureSlot(p.model, "normal_diffuse_r")
                                                                      ? "bakeable"
                                                                      : "bakeable (its model has no normal-map slots)");
      return kExitOk;
    }
    // Which parts: names first, then model names; default every skin part.
    std::vector<std::string> wanted = a.all("part");
    if (wanted.empty()) wanted.push_back("skin");
    std::vector<int> chosen;
    if (auto e = chooseBakeParts(scene, wanted, chosen); !e.empty()) {
      printError("bake: " + e);
      return kExitUsage;
    }
    const bool bench = a.has("bench");
    const std::string out = a.has("out") ? a.get("out") : bench ? "" : bakeCachePath(look);
    if (out.empty() && !bench) {
      printError("bake: no cache folder (set HOME or EYETOOTH_CACHE_DIR) and no --out");
      return kExitUsage;
    }
    if (auto e = bench ? std::string() : prepareBakeFolder(out); !e.empty()) {
      printError("bake: " + e);
      return kExitFailure;
    }

    LightStageSettings settings = LightStageSettings::fromLook(look);
    settings.threads = threads;
    const auto t0 = std::chrono::steady_clock::now();
    RayScene rays(scene);
    if (!quiet)
      std::fprintf(stderr, "eyetooth: bake: %zu triangles in the BVH (%.2f s); %d part(s) at %d², %d paths/texel\n",
                   rays.triangleCount(), std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
                   int(chosen.size()), settings.size, settings.samples);
    signal(SIGINT, onSignal);
    signal(SIGTERM, onSignal);
    std::vector<LightStageMaps> maps;
    uint64_t totalRays = 0;
    for (size_t n = 0; n < chosen.size(); ++n) {
      const ScenePart& p = scene.parts[size_t(chosen[n])];
      const auto tp = std::chrono::steady_clock::now();
      auto progress = [&](double f, uint64_t r) {
        if (quiet || !tty) return;
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - tp).count();
        const int width = 30, fill = int(f * width);
        std::string bar(size_t(fill), '=');
        bar += std::string(size_t(width - fill), ' ');
        std::fprintf(stderr, "\r[%zu/%zu] %-14s [%s] %3d%%  %.2f Mrays/s  ETA %s ", n + 1, chosen.size(), p.name.c_str(),
                     bar.c_str(), int(f * 100), el > 0 ? double(r) / el * 1e-6 : 0.0,
                     formatEta(f > 0.01 ? el / f - el : -1).c_str());
        std::fflush(stderr);
      };
      LightStageMaps m = bakePart(scene, rays, chosen[n], look, settings, progress, &g_bakeCancel);
      if (!quiet) {
        if (tty) std::fprintf(stderr, "\r\033[K");
        std::fprintf(stderr, "eyetooth: bake: %s (%s): %zu texels, %.1f s, %.2f Mrays/s%s\n", p.name.c_str(),
                     shadingModelInfo(p.model).name, m.texelsCovered, m.seconds,
                     m.seconds > 0 ? double(m.rays) / m.seconds * 1e-6 : 0.0,
                     m.texelsOverlapping > m.texelsCovered / 20 ? " (warning: overlapping UVs; the bake mixes them)" : "");
      }
      totalRays += m.rays;
      maps.push_back(std::move(m));
    }
    if (bench) {
      // Machine-readable speed (docs/VIRTUAL_LIGHT_STAGE.md, Speed): nothing is written.
      std::printf("{\n  \"size\": %d, \"samples\": %d, \"threads\": %d, \"triangles\": %zu,\n  \"parts\": [",
                  settings.size, settings.samples,
                  settings.threadCount(), rays.triangleCount());
      double secs = 0.0;
      for (size_t i = 0; i < maps.size(); ++i) {
        const LightStageMaps& m = maps[i];
        secs += m.seconds;
        std::printf("%s\n    {\"part\": \"%s\", \"texels\": %zu, \"rays\": %llu, \"seconds\": %.3f, \"rays_per_second\": %.0f}",
                    i ? "," : "", m.part.c_str(), m.texelsCovered, static_cast<unsigned long long>(m.rays), m.seconds,
                    m.seconds > 0 ? double(m.rays) / m.seconds : 0.0);
      }
      std::printf("\n  ],\n  \"rays\": %llu, \"seconds\": %.3f, \"rays_per_second\": %.0f\n}\n",
                  static_cast<unsigned long long>(totalRays), secs, secs > 0 ? double(totalRays) / secs : 0.0);
      return kExitOk;
    }
    BakeRunInfo info = bakeRunInfo(look, scene, settings,
                                   std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), totalRays);
    info.normalFormat = format;
    info.writeUniform = !a.has("no-uniform");
    writeBake(out, maps, info);
    std::printf("baked %zu part(s) into %s in %.1f s (%.2f Mrays/s)\n", maps.size(), out.c_str(), info.seconds,
                info.seconds > 0 ? double(totalRays) / info.seconds * 1e-6 : 0.0);
    return kExitOk;
  } catch (const BakeCancelled&) {
    if (tty && !quiet) std::fprintf(stderr, "\n");
    printError("bake: cancelled; nothing was written");
    return 130;
  } catch (const std::exception& e) {
    printError(std::string("bake: ") + e.what());
    return kExitFailure;
  }
}

}  // namespace eyetooth
