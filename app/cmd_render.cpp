// eyetooth render: one image of a look, headless.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "app/cli_args.h"
#include "app/huge_pages.h"
#include "app/commands.h"
#include "app/export/frame_encoder.h"
#include "app/look_args.h"
#include "app/render_path.h"
#include "app/shared_options.h"
#include "app/timing.h"
#include "render/gl/gl_context.h"
#include "render/gl/gl_debug.h"
#include "render/core/framing.h"
#include "render/core/exr_writer.h"
#include "render/core/image.h"
#include "render/core/memory_budget.h"
#include "render/core/mesh_import.h"
#include "render/gl/renderer.h"
#include "render/gl/shader_program.h"

namespace eyetooth {

int cmdRender(const std::vector<std::string>& argv) {
  const std::vector<cli::OptionSpec> specs = cli::join({
      cli::group("Output", {
          {"out", "FILE", "Output image: .png/.jpg (tone-mapped sRGB) or .exr (linear half float); default eyetooth.png"},
          imageSizeOption(),
          {"transparent", "", "Background black with alpha 0 (alpha = coverage; PNG gets an alpha channel), as turntable"},
          {"cryptomatte", "", "EXR: CryptoMaterial mattes (4 ranks) for compositors; antialiased with --supersample"},
          {"aovs", "LIST", "EXR only: the AOV layers beside the beauty, comma-separated (diffuse,specular,ao,normal,depth,material), all (default, as turntables) or none"},
      }),
      {supersampleOption()},
      pathRenderOptionSpecs(),
      lookOptionSpecs(),
      {memoryLimitOption()},
  });
  cli::ParsedArgs args;
  if (auto e = cli::parseArgs(specs, argv, args); !e.empty()) {
    printError("render: " + e);
    return kExitUsage;
  }
  if (args.has("help")) {
    std::printf("usage: eyetooth render [-o FILE] [-s WxH] [--supersample S] [-p FILE] [--mesh FILE] [--view NAME]\n"
                "                       [--set NAME=VALUE]... [--engine raster|path [--spp N] [--brdf physical|spec]]\n\n"
                "Renders one image of the look headless and writes it atomically.\n\n%s",
                cli::formatOptions(specs).c_str());
    return kExitOk;
  }
  const std::string out = args.get("out", "eyetooth.png");
  int w = 1280, h = 720;
  if (auto e = cli::parseSize(args.get("size", "1280x720"), kMaxImageDim, w, h); !e.empty()) {
    printError("render: " + e);
    return kExitUsage;
  }
  int ss = 1;  // antialiasing: render ss*w x ss*h, filtered down like a turntable frame (app/export/frame_encoder.h)
  if (auto e = supersampleFromArgs(args, ss); !e.empty()) {
    printError("render: " + e);
    return kExitUsage;
  }
  if (w * ss > kMaxImageDim || h * ss > kMaxImageDim) {
    printError("render: --supersample " + args.get("supersample") + ": " + std::to_string(w * ss) + "x" +
               std::to_string(h * ss) + " exceeds " + std::to_string(kMaxImageDim));
    return kExitUsage;
  }
  size_t memoryLimit = 0;
  if (auto e = memoryLimitBytes(args.get("memory-limit"), memoryLimit); !e.empty()) {
    printError("render: " + e);
    return kExitUsage;
  }
  if (auto e = checkMemory("a render of " + std::to_string(w * ss) + "x" + std::to_string(h * ss),
                           estimateFrameMemory(w * ss, h * ss, 0, 0, 1), memoryLimit);
      !e.empty()) {
    printError("render: " + e);
    return kExitUsage;
  }
  if (imageFileKindFor(out) != ImageFileKind::Unknown && imageFileKindFor(out) != ImageFileKind::Hdr)
    if (auto e = makeOutputFolder(out); !e.empty()) {
      printError("render: " + e);
      return kExitFailure;
    }
  if (auto e = checkWritableImagePath(out); !e.empty()) {
    printError("render: " + e);
    return kExitUsage;
  }
  HeadlessOptions gl;
  if (auto e = glFromArgs(args, gl); !e.empty()) {
    printError("render: " + e);
    return kExitUsage;
  }
  Look look;
  if (auto e = lookFromArgs(args, look); !e.empty()) {
    printError(e);
    return kExitUsage;
  }
  const bool transparent = args.has("transparent"), cryptomatte = args.has("cryptomatte");
  if (cryptomatte && imageFileKindFor(out) != ImageFileKind::Exr) {
    printError("render: --cryptomatte: '" + out + "' is not an EXR; Cryptomatte layers live in .exr files");
    return kExitUsage;
  }
  if (transparent) {  // black behind the scene; the surface pass's alpha is coverage (as turntable)
    if (imageFileKindFor(out) == ImageFileKind::Jpeg) {
      printError("render: --transparent: '" + out + "' is a JPEG, which has no alpha; use .png or .exr");
      return kExitUsage;
    }
    look.setI(P::background_mode, 2);
    look.setV3(P::background_color, glm::vec3(0.0f));
  }
  const std::string engine = args.get("engine", "raster");
  if (engine != "raster" && engine != "path") {
    printError("render: --engine '" + engine + "': expected raster or path");
    return kExitUsage;
  }
  if (engine == "path") {
    if (ss > 1) {
      printError("render: --supersample is for the raster engine; the path engine antialiases with its samples (--spp)");
      return kExitUsage;
    }
    return renderWithPathTracer(args, look, w, h, out, transparent);
  }
  for (const char* pathOnly : {"spp", "brdf", "seed", "threads"})
    if (args.has(pathOnly)) {
      printError(std::string("render: --") + pathOnly + " needs --engine path");
      return kExitUsage;
    }
  const bool verbose = args.has("verbose");
  try {
    const auto t0 = SteadyClock::now();
    auto context = createHeadlessContext(gl);
#ifndef NDEBUG
    enableGlDebug();
#endif
    if (verbose) {
      const GlInfo info = queryGlInfo();
      std::fprintf(stderr, "eyetooth: GL %s | %s | %s (%s); malloc huge pages %s\n", info.vendor.c_str(),
                   info.renderer.c_str(), info.version.c_str(), context->platform().c_str(), hugePagesOn() ? "on" : "off");
    }
    const double contextMs = msSince(t0);
    ShaderLibrary shaders(ShaderSources::fromEnvironment());
    Renderer renderer(shaders);
    auto tPhase = SteadyClock::now();
    const SceneParts& parts = renderer.sceneParts(look);
    const double sceneMs = msSince(tPhase);
    if (!parts.unitsNote.empty() && parts.unitsNote.find("guessed") != std::string::npos)
      std::fprintf(stderr, "eyetooth: %s\n", parts.unitsNote.c_str());
    if (const std::string view = viewFromArgs(args); !view.empty()) {
      if (auto e = applyView(parts, view, float(w) / float(h), look); !e.empty()) {
        printError("render: --view: " + e);
        return kExitUsage;
      }
      if (verbose) {  // the camera the view chose, as overrides to keep it in a preset
        const glm::vec3 p = look.v3(P::camera_position), t = look.v3(P::camera_target);
        std::fprintf(stderr, "eyetooth: view %s: --set camera.position=%.1f,%.1f,%.1f --set camera.target=%.1f,%.1f,%.1f"
                     " --set camera.fov=%.1f\n", view.c_str(), p.x, p.y, p.z, t.x, t.y, t.z, look.f(P::camera_fov));
      }
    }
    renderer.updatePupil(look, -1.0);  // a still image shows the settled pupil
    tPhase = SteadyClock::now();
    renderer.render(look, w * ss, h * ss);
    glFinish();
    const double renderMs = msSince(tPhase);
    const EnvironmentGpu& env = renderer.environment();
    if (!env.error().empty()) throw std::runtime_error(env.error());
    if (!env.warning().empty()) std::fprintf(stderr, "eyetooth: warning: %s\n", env.warning().c_str());
    if (verbose && env.valid()) {
      const EnvironmentTiming& t = env.timing();
      std::fprintf(stderr, "eyetooth: environment %s: %d^2 cube, prefilter %.1f ms (%s: upload %.1f, cube %.1f, E_d %.1f, "
                   "E_k %.1f, cache %.1f)\n", env.sourceName().c_str(), env.sourceFaceSize(), t.totalMs(),
                   t.fromCache ? "from the disk cache" : "computed", t.uploadMs, t.cubeMs, t.diffuseMs, t.specularMs,
                   t.cacheMs);
    }
    const ImageFileKind kind = imageFileKindFor(out);
    std::vector<Aov> aovChoice;
    if (kind == ImageFileKind::Exr) {
      const std::vector<Aov> available = renderer.availableAovs();
      if (auto e = parseAovList(args.get("aovs", "all"), available, aovChoice); !e.empty()) {
        printError("render: " + e);
        return kExitUsage;
      }
    }
    tPhase = SteadyClock::now();
    Image img = isDisplayKind(kind) ? renderer.readDisplay() : renderer.readLinear(look);
    if (ss > 1) img = isDisplayKind(kind) ? downsampleDisplay(std::move(img), w, h) : downsampleColour(std::move(img), w, h);
    if (transparent && isDisplayKind(kind)) {  // the tone map writes alpha 1: coverage from the linear image
      Image linear = renderer.readLinear(look);
      if (ss > 1) linear = downsampleColour(std::move(linear), w, h);
      for (size_t p = 0; p < size_t(w) * h; ++p) img.pixels[p * 4 + 3] = std::clamp(linear.pixels[p * 4 + 3], 0.0f, 1.0f);
      straightenDisplayAlpha(img);
    } else if (isDisplayKind(kind)) {  // opaque 8-bit files: RGB only, as a turntable's
      img = rgbOf(img);
    }
    for (const std::string& warning : renderer.sceneWarnings())
      std::fprintf(stderr, "eyetooth: warning: %s\n", warning.c_str());
    // EXR: the beauty plus the AOV layers, as a turntable frame's (app/export/frame_encoder.h).
    std::vector<std::pair<Aov, Image>> aovs;
    if (kind == ImageFileKind::Exr)
      for (Aov a : aovChoice) {
        Image aov = renderer.readAov(a, look);
        aovs.emplace_back(a, aovLayout(a).isData ? downsampleData(std::move(aov), ss) : downsampleColour(std::move(aov), w, h));
      }
    // Cryptomatte: the material ids at the rendered size, so supersampled edges get coverage.
    const Image cryptoSamples = cryptomatte ? renderer.readAov(Aov::MaterialId, look) : Image();
    const double readMs = msSince(tPhase);
    tPhase = SteadyClock::now();
    if (kind == ImageFileKind::Exr) {
      FrameExrOptions eo;
      eo.transparent = transparent;
      eo.attributes = {{"eyetooth:engine", "raster"}};
      eo.cryptomatte = cryptomatte;
      eo.cryptoSamples = cryptomatte ? &cryptoSamples : nullptr;
      eo.cryptoSupersample = ss;
      writeFrameExr(out, std::move(img), aovs, look, eo);
    } else {
      writeImage(out, img);
    }
    const double writeMs = msSince(tPhase);
    const double ms = msSince(t0);
    std::printf("wrote %s (%dx%d)\n", out.c_str(), w, h);
    if (verbose && !renderer.sceneParts(look).eyes.empty())
      std::fprintf(stderr, "eyetooth: pupil %.2f mm\n", renderer.pupilDiameterMm());
    if (verbose)
      std::fprintf(stderr, "eyetooth: total %.1f ms (GL context %.0f, scene %.0f, first frame with shaders, textures and "
                   "environment %.0f, read back and filter %.0f, write %.0f)\n", ms, contextMs, sceneMs, renderMs, readMs,
                   writeMs);
  } catch (const MeshImportError& e) {  // bad input: the mesh file
    printError(std::string("render: ") + e.what());
    return kExitUsage;
  } catch (const std::exception& e) {
    printError(std::string("render: ") + e.what());
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace eyetooth
