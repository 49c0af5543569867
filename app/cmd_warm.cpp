// eyetooth warm: compiles the shader variants a look's frames need, ahead of the frames.
//
// Mesa's llvmpipe compiles (LLVM) a variant of each program at its first draw in a new state
// (framebuffer and texture formats, samplers, sizes that are powers of two): 0.2-2.5 s each on
// this project's 2-core machines, 2-3.5 s for the default look's first frame. Mesa keeps them in
// its disk cache (MESA_SHADER_CACHE_DIR), so a second process draws them from there in
// milliseconds. The editor runs this command once per GL driver and eyetooth build on its first
// start (app/editor/shader_warmup.h) so that its UI thread never waits for those compiles: the
// same renderer, the same scene and the same frames the viewport draws first (the look at the
// viewport's size, then its interaction frames at each divisor), nothing written but the caches
// and, with --program-record, the list of the programs built (the editor builds them ahead).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <stdexcept>

#ifdef __linux__
#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>
#endif

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/look_args.h"
#include "app/shared_options.h"
#include "app/timing.h"
#include "render/core/framing.h"
#include "render/core/interaction.h"
#include "render/core/mesh_import.h"
#include "render/gl/gl_context.h"
#include "render/gl/pass_accumulate.h"
#include "render/gl/renderer.h"
#include "render/gl/shader_program.h"

namespace eyetooth {

int cmdWarm(const std::vector<std::string>& argv) {
  cli::OptionSpec size = imageSizeOption();
  size.help = "The viewport's size in pixels (default 1280x720): the frames drawn are that size and its interaction frames";
  const std::vector<cli::OptionSpec> specs = cli::join({
      cli::group("Output", {size, {"frames", "WHICH", "all (default), full (the look at rest) or interaction (its interaction frames): two processes, one each, compile on two cores"}}),
      lookOptionSpecs(),
      cli::group("Pipeline", {
          {"renderer", "NAME", "Fail (exit 1) unless the GL renderer is NAME: the variants are the driver's own (the editor passes its own)"},
          {"parent", "PID", "End when process PID, the one that started this one, ends (the editor's children)"},
          {"program-record", "FILE", "Also write the keys of the programs the frames built to FILE, one a line (the editor builds them ahead of its first frame)"},
      }),
  });
  cli::ParsedArgs args;
  if (auto e = cli::parseArgs(specs, argv, args); !e.empty()) {
    printError("warm: " + e);
    return kExitUsage;
  }
  if (args.has("help")) {
    std::printf("usage: eyetooth warm [-s WxH] [-p FILE] [--mesh FILE] [--set NAME=VALUE]...\n\n"
                "Compiles the shader variants a look's frames need into the GL driver's disk cache (Mesa:\n"
                "MESA_SHADER_CACHE_DIR) and fills eyetooth's caches (environments, eye textures), writing\n"
                "nothing else: the look at the given size, then the editor's interaction frames of it. The\n"
                "editor runs it once per GL driver and eyetooth build, on its first start, so that its window\n"
                "never waits for a compile; a render farm's node can run it before its first frame.\n\n%s",
                cli::formatOptions(specs).c_str());
    return kExitOk;
  }
  int w = 1280, h = 720;
  if (auto e = cli::parseSize(args.get("size", "1280x720"), kMaxImageDim, w, h); !e.empty()) {
    printError("warm: " + e);
    return kExitUsage;
  }
  HeadlessOptions gl;
  if (auto e = glFromArgs(args, gl); !e.empty()) {
    printError("warm: " + e);
    return kExitUsage;
  }
  Look look;
  if (auto e = lookFromArgs(args, look); !e.empty()) {
    printError(e);
    return kExitUsage;
  }
  const std::string frames = args.get("frames", "all");
  if (frames != "all" && frames != "full" && frames != "interaction") {
    printError("warm: --frames '" + frames + "': expected all, full or interaction");
    return kExitUsage;
  }
  const bool verbose = args.has("verbose");
  int parent = 0;
  if (args.has("parent")) {
    if (auto e = cli::parseInteger("parent", args.get("parent"), 1, 4194304, parent); !e.empty()) {
      printError("warm: " + e);
      return kExitUsage;
    }
#ifdef __linux__
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != pid_t(parent)) return kExitFailure;  // it ended before the line above
#endif
  }
  try {
    const auto t0 = SteadyClock::now();
    auto context = createHeadlessContext(gl);
    if (args.has("renderer") && queryGlInfo().renderer != args.get("renderer")) {
      printError("warm: the GL renderer is '" + queryGlInfo().renderer + "', not '" + args.get("renderer") +
                 "': its variants would not be the ones asked for");
      return kExitFailure;
    }
    ShaderLibrary shaders(ShaderSources::fromEnvironment());
    Renderer renderer(shaders);
    const SceneParts& parts = renderer.sceneParts(look);
    if (const std::string view = viewFromArgs(args); !view.empty())
      if (auto e = applyView(parts, view, float(w) / float(h), look); !e.empty()) {
        printError("warm: --view: " + e);
        return kExitUsage;
      }
    renderer.updatePupil(look, -1.0);
    // In bands, as the editor draws its frames: a band's clears are scissored, and Mesa clears a
    // scissored target by drawing a quad, through variants of their own (64 ms to compile at
    // the editor's first banded frame otherwise).
    constexpr int kBands = 2;
    auto tPhase = SteadyClock::now();
    if (frames != "interaction") {
      renderer.render(look, w, h, kBands);
      glFinish();
      // A map that did not load: the frame drew (with the fallback), its variants compiled.
      if (!renderer.environment().error().empty())
        std::fprintf(stderr, "eyetooth: warning: %s\n", renderer.environment().error().c_str());
      // The viewport's antialiasing at rest averages its frames (editor only, but the same pass).
      AccumulatePass accumulate;
      accumulate.add(shaders, renderer.displayTexture(), 0);
      glFinish();
      if (verbose) std::fprintf(stderr, "eyetooth: warm: the look at %dx%d: %.0f ms\n", w, h, msSince(tPhase));
    }
    // The interaction frames (render/core/interaction.h) at each divisor from the editor's
    // first (its warm-up frame) on: their programs are variants of their own (shadow.quality =
    // fast), and a size that is a power of two samples its frame's textures through variants of
    // their own too. (Divisor 1, the full size, is a fast GPU's, which compiles at link time.)
    const Look moving = interactionLook(look);
    for (int d = kInteractionStartDivisor; d <= kInteractionMaxDivisor && frames != "full"; ++d) {
      tPhase = SteadyClock::now();
      const int iw = std::max(1, w / d), ih = std::max(1, h / d);
      renderer.render(moving, iw, ih, kBands);
      glFinish();
      if (verbose) std::fprintf(stderr, "eyetooth: warm: interaction frame %dx%d: %.0f ms\n", iw, ih, msSince(tPhase));
    }
    for (const std::string& warning : renderer.sceneWarnings())
      std::fprintf(stderr, "eyetooth: warning: %s\n", warning.c_str());
    if (args.has("program-record")) {  // a help, not the job: the caches are warm either way
      try {
        writeProgramRecord(args.get("program-record"), shaders.usedKeys(), shaders.usedKeys().size());
      } catch (const std::exception& e) {
        std::fprintf(stderr, "eyetooth: warning: warm: --program-record: %s\n", e.what());
      }
    }
    if (verbose) std::fprintf(stderr, "eyetooth: warm: total %.0f ms\n", msSince(t0));
  } catch (const MeshImportError& e) {  // bad input: the mesh file
    printError(std::string("warm: ") + e.what());
    return kExitUsage;
  } catch (const std::exception& e) {
    printError(std::string("warm: ") + e.what());
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace eyetooth
