#include "app/render_path.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdio>
#include <stdexcept>

#include "app/commands.h"
#include "app/export/frame_encoder.h"
#include "app/look_args.h"
#include "app/shared_options.h"
#include "app/timing.h"
#include "render/core/exr_writer.h"
#include "render/core/framing.h"
#include "render/core/image.h"
#include "render/core/mesh_import.h"
#include "render/core/params.h"
#include "render/core/scene_parts.h"
#include "render/offline/path_tracer.h"

namespace eyetooth {

namespace {

std::atomic<bool> g_cancel{false};
void onSignal(int) { g_cancel = true; }

}  // namespace

std::vector<cli::OptionSpec> pathRenderOptionSpecs() {
  auto pathOnly = [](cli::OptionSpec s) {  // a shared option the raster engine does not read
    s.help = "path: " + std::string(1, char(std::tolower((unsigned char)s.help[0]))) + s.help.substr(1);
    return s;
  };
  return cli::group("Engine", {
      {"engine", "raster|path", "raster (default): the real-time look; path: the path-traced reference (CPU, Embree)"},
      {"spp", "N", "path: samples per pixel, 1..1048576 (default 64; noise falls as 1/sqrt(N))"},
      {"brdf", "physical|spec", "path: physical (default: scattering, refraction, area lights) or spec (the real-time BRDFs, full visibility)"},
      {"seed", "S", "path: random seed, 0..4294967295 (default 1); the same seed gives the same image bit for bit"},
      pathOnly(threadsOption()),
      pathOnly(quietOption()),
  });
}

int renderWithPathTracer(const cli::ParsedArgs& args, Look& look, int w, int h, const std::string& out,
                         bool transparent) {
  PathSettings settings;
  int spp = 64;
  long long seed = settings.seed;
  std::string err;
  if (args.has("spp")) err = cli::parseInteger("spp", args.get("spp"), 1, 1 << 20, spp);
  if (err.empty() && args.has("seed")) err = cli::parseInteger("seed", args.get("seed"), 0LL, 4294967295LL, seed);
  if (err.empty()) err = threadsFromArgs(args, settings.threads);
  if (!err.empty()) {
    printError("render: " + err);
    return kExitUsage;
  }
  settings.seed = uint32_t(seed);
  const std::string brdf = args.get("brdf", "physical");
  if (brdf != "physical" && brdf != "spec") {
    printError("render: --brdf '" + brdf + "': expected physical or spec");
    return kExitUsage;
  }
  settings.brdf = brdf == "spec" ? PathSettings::Brdf::Spec : PathSettings::Brdf::Physical;
  const bool quiet = args.has("quiet"), tty = isatty(2) != 0;
  // From the start: an interrupt during the scene's setup cancels too (and a SIGINT that was
  // ignored by the parent, as for a shell's background job, is caught again).
  signal(SIGINT, onSignal);
  signal(SIGTERM, onSignal);
  try {
    const auto t0 = SteadyClock::now();
    SceneBuilder builder;
    const SceneParts& scene = builder.build(look);
    if (const std::string view = viewFromArgs(args); !view.empty())
      if (auto e = applyView(scene, view, float(w) / float(h), look); !e.empty()) {
        printError("render: --view: " + e);
        return kExitUsage;
      }
    for (const std::string& warning : scene.warnings) std::fprintf(stderr, "eyetooth: warning: %s\n", warning.c_str());
    PathTracer tracer(scene, look, w, h, settings);
    if (!quiet)
      std::fprintf(stderr, "eyetooth: path: %dx%d, %d spp, %s BRDFs, %d threads, pupil %.2f mm (setup %.1f s)\n", w, h, spp,
                   brdf.c_str(), settings.threadCount(), tracer.pupilDiameterMm(), msSince(t0) / 1000.0);
    const auto tr = SteadyClock::now();
    // Progressive passes (1, 1, 2, 4, ... at most 16 samples): the bar moves early on.
    int pass = 1;
    while (tracer.samplesDone() < spp || g_cancel) {
      const int n = std::min(pass, spp - tracer.samplesDone());
      const int before = tracer.samplesDone();
      auto progress = [&](double f) {
        if (quiet || !tty) return;
        const double el = msSince(tr) / 1000.0, doneF = (before + f * n) / spp;
        const int width = 30, fill = int(doneF * width);
        std::string bar(size_t(fill), '=');
        bar += std::string(size_t(width - fill), ' ');
        std::fprintf(stderr, "\r[%s] %d/%d spp  %.2f Mrays/s  ETA %s ", bar.c_str(), before, spp,
                     el > 0 ? double(tracer.rays()) / el * 1e-6 : 0.0,
                     formatEta(doneF > 0.01 ? el / doneF - el : -1).c_str());
        std::fflush(stderr);
      };
      if (g_cancel || !tracer.addSamples(n, progress, &g_cancel)) {
        if (tty && !quiet) std::fprintf(stderr, "\r\033[K");
        printError("render: interrupted after " + std::to_string(tracer.samplesDone()) + " of " + std::to_string(spp) +
                   " samples; nothing written");
        return 130;
      }
      pass = std::min(pass * 2, 16);
    }
    const double secs = msSince(tr) / 1000.0;
    if (!quiet) {
      if (tty) std::fprintf(stderr, "\r\033[K");
      std::fprintf(stderr, "eyetooth: path: %d spp in %.1f s (%.2f Mrays/s)\n", spp, secs,
                   secs > 0 ? double(tracer.rays()) / secs * 1e-6 : 0.0);
    }
    const Image beauty = tracer.beauty();
    const ImageFileKind kind = imageFileKindFor(out);
    if (kind == ImageFileKind::Exr) {
      const std::vector<std::pair<Aov, Image>> aovs = {
          {Aov::Normal, tracer.normalAov()}, {Aov::Depth, tracer.depthAov()}, {Aov::MaterialId, tracer.materialAov()}};
      FrameExrOptions eo;
      eo.transparent = transparent;
      eo.cryptomatte = args.has("cryptomatte");  // from the material AOV: one sample a pixel
      eo.attributes = {{"eyetooth:engine", "path"},
                       {"eyetooth:brdf", brdf},
                       {"eyetooth:spp", std::to_string(spp)},
                       {"eyetooth:seed", std::to_string(settings.seed)}};
      writeFrameExr(out, beauty, aovs, look, eo);
    } else if (isDisplayKind(kind)) {
      Image display = displayFromLinear(beauty, look);
      if (transparent) {  // alpha = coverage, as the raster's
        for (size_t p = 0; p < size_t(w) * h; ++p) display.pixels[p * 4 + 3] = beauty.pixels[p * 4 + 3];
        straightenDisplayAlpha(display);
      } else {  // opaque 8-bit files: RGB only
        display = rgbOf(display);
      }
      writeImage(out, display);
    } else {
      writeImage(out, beauty);
    }
    std::printf("wrote %s (%dx%d, path traced, %d spp)\n", out.c_str(), w, h, spp);
  } catch (const MeshImportError& e) {
    printError(std::string("render: ") + e.what());
    return kExitUsage;
  } catch (const std::exception& e) {
    printError(std::string("render: ") + e.what());
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace eyetooth
