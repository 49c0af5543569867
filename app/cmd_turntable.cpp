// eyetooth turntable: a frame sequence of the look turning, headless. The work is done by
// TurntableExporter (app/export/); this file is options, progress, signals and ffmpeg.
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/export/mp4_encoder.h"
#include "app/export/turntable_exporter.h"
#include "app/export/turntable_merge.h"
#include "app/look_args.h"
#include "app/shared_options.h"
#include "render/core/framing.h"
#include "render/core/atomic_file.h"
#include "render/gl/gl_context.h"
#include "render/gl/shader_program.h"

namespace fs = std::filesystem;

namespace eyetooth {

namespace {

std::atomic<bool> g_cancel{false};
volatile sig_atomic_t g_signal = 0;

// First signal: stop after the frames in flight. A second one: the default action at once
// (temporary files a killed writer leaves are removed by the next run).
void onSignal(int sig) {
  if (g_cancel.load()) {
    signal(sig, SIG_DFL);
    raise(sig);
    return;
  }
  g_signal = sig;
  g_cancel = true;  // lock-free atomic: safe in a handler
}

std::string formatDuration(double s) {
  if (s < 0 || !std::isfinite(s)) return "--:--";
  const long t = long(s + 0.5);
  char buf[32];
  if (t >= 3600) std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  else std::snprintf(buf, sizeof buf, "%ld:%02ld", t / 60, t % 60);
  return buf;
}

void printProgress(const ExportProgress& p, bool tty) {
  if (tty) {
    const int width = 28;
    const int fill = p.total > 0 ? int(double(width) * p.done / p.total) : 0;
    std::string bar(size_t(fill), '#');
    bar.resize(size_t(width), '-');
    std::fprintf(stderr, "\r[%s] %d/%d  %.2f fps  ETA %s  %s\033[K", bar.c_str(), p.done, p.total, p.fps,
                 formatDuration(p.etaS).c_str(), fs::path(p.lastFile).filename().c_str());
    if (p.done == p.total) std::fprintf(stderr, "\n");
  } else if (p.written > 0) {
    std::fprintf(stderr, "eyetooth: turntable: frame %d done (%d/%d, %.2f fps, ETA %s) %s\n", p.lastFrame, p.done,
                 p.total, p.fps, formatDuration(p.etaS).c_str(), p.lastFile.c_str());
  }
  std::fflush(stderr);
}

// turntable --merge WHERE [--manifest FILE] [--mp4 FILE [--fps F]] [--overwrite] [--quiet]
int mergeFragments(const cli::ParsedArgs& args) {
  auto usage = [](const std::string& e) {
    printError("turntable: " + e);
    return kExitUsage;
  };
  static const char* kAllowed[] = {"merge", "manifest", "mp4", "fps", "overwrite", "quiet", "verbose"};
  for (auto& [name, values] : args.values)
    if (std::find(std::begin(kAllowed), std::end(kAllowed), name) == std::end(kAllowed))
      return usage("--merge takes only --manifest, --mp4, --fps, --overwrite and --quiet, not --" + name +
                   ": the tasks' settings come from their fragments");
  const std::string mp4 = args.get("mp4");
  std::string ffmpeg;
  if (!mp4.empty()) {
    if (fs::path(mp4).extension() != ".mp4") return usage("--mp4 '" + mp4 + "': the file name must end in .mp4");
    ffmpeg = findFfmpeg();
    if (ffmpeg.empty()) return usage("--mp4: ffmpeg was not found on PATH; install it (e.g. apt install ffmpeg)");
    if (fs::exists(mp4) && !args.has("overwrite")) return usage("'" + mp4 + "' already exists: use --overwrite to encode it again");
    if (auto e = makeOutputFolder(mp4); !e.empty()) return usage("--mp4: " + e);
  }
  MergeResult r;
  if (auto e = mergeTurntableFragments(args.get("merge"), args.get("manifest"), r); !e.empty()) return usage(e);
  const bool quiet = args.has("quiet");
  for (const std::string& w : r.warnings) std::fprintf(stderr, "eyetooth: warning: %s\n", w.c_str());
  if (!mp4.empty()) {
    double fps = r.fps;
    if (args.has("fps"))
      if (auto e = cli::parseReal("fps", args.get("fps"), 0.0, kMaxFps, fps, true); !e.empty()) return usage(e);
    const FramePattern* source = nullptr;
    std::vector<FramePattern> patterns(r.outputs.size());
    for (size_t i = 0; i < r.outputs.size() && !source; ++i)
      if (patterns[i].parse(r.outputs[i]).empty() && isDisplayKind(imageFileKindFor(patterns[i].expand(1))))
        source = &patterns[i];
    if (!source) return usage("--mp4 needs .png or .jpg frames, and the tasks wrote only " + r.outputs.at(0));
    try {
      encodeMp4(ffmpeg, *source, r.range, fps, mp4);
    } catch (const std::exception& e) {
      printError(std::string("turntable: ") + e.what());
      return kExitFailure;
    }
  }
  if (!quiet) {
    std::printf("merged %zu fragments (frames %d-%d of %d) into %s\n", r.fragments.size(), r.range.first, r.range.last,
                r.frames, r.manifestPath.c_str());
    if (!mp4.empty()) std::printf("wrote %s\n", mp4.c_str());
  }
  return kExitOk;
}

}  // namespace

int cmdTurntable(const std::vector<std::string>& argv) {
  const std::vector<cli::OptionSpec> specs = cli::join({
      cli::group("Output", {
          {"out", "PATTERN", "Frame files, e.g. out/frame_####.exr or out/f_%04d.png; .exr: beauty + AOV layers, "
                             ".png/.jpg: tone-mapped 8-bit (give several --out for several formats)", true},
          imageSizeOption(),
          {"transparent", "", "Background black with alpha 0 (alpha = coverage)"},
          {"aovs", "LIST", "EXR layers beside the beauty: all (default), none, or a list of diffuse,specular,ao,normal,depth,material"},
          {"cryptomatte", "", "EXR: CryptoMaterial mattes (4 ranks) for Nuke, Fusion, Resolve; antialiased with --supersample"},
          {"compression", "NAME", "EXR compression: zip (default), piz, dwaa, dwab, zips, rle, pxr24, b44, b44a, none"},
          {"mp4", "FILE", "Also encode the .png/.jpg frames to an H.264 MP4 with ffmpeg"},
          {"manifest", "FILE", "Manifest JSON (default: beside the frames, e.g. out/frame.manifest.json)"},
          {"resume", "", "Keep frames that are already complete and valid, render the rest"},
          {"overwrite", "", "Replace existing frames"},
      }),
      cli::group("Turn", {
          {"frames", "N", "Frames in the turn: frame f shows angle*(f-1)/N (default 120, or LAST of --range)"},
          {"range", "FIRST-LAST", "Frames to render, 1-based inclusive (default 1-N); LAST may exceed N. A part of the sequence writes a manifest fragment (render farms: docs/TURNTABLE.md)"},
          {"turn", "WHAT", "What turns: model (default), environment, light (light0), camera (orbit)"},
          {"angle", "DEG", "Total turn over N frames in degrees, -36000..36000 (default 360)"},
          {"axis", "AXIS", "x, y (default) or z; model and environment turn about y only"},
          {"direction", "DIR", "ccw (default) or cw, seen looking down the axis from its + end"},
          {"blendshape", "NAME=FROM:TO", "Animate a blendshape's weight from frame 1 to frame N, e.g. mouthSmile_L=0:0.8", true},
          {"pupil", "MODE", "settle (default: each frame's pupil settled) or animate (adapts over 1/fps per frame)"},
          {"fps", "FPS", "Frame rate of --pupil animate and --mp4, in (0, 1000] (default 24)"},
      }),
      cli::group("Render farm", {
          {"task", "K", "Task K (1-based, e.g. $SLURM_ARRAY_TASK_ID) of --frames-per-task chunks: the range of frames it renders"},
          {"frames-per-task", "C", "Frames per farm task (with --task and --frames)"},
          {"merge", "WHERE", "Merge the tasks' manifest fragments in folder WHERE (or WHERE = out/NAME.manifest.json) into the whole manifest; checks every frame; with --mp4 also encodes the movie"},
      }),
      cli::group("Camera", {
          {"camera-position", "X,Y,Z", "Camera position (overrides the preset's camera.position)"},
          {"camera-target", "X,Y,Z", "Point the camera looks at (overrides camera.target)"},
          {"fov", "DEG", "Vertical field of view (overrides camera.fov)"},
      }),
      {supersampleOption()},
      lookOptionSpecs(),
      cli::group("Pipeline", {
          {"no-async", "", "Read back and write each frame before rendering the next (for comparison)"},
          {"writers", "N", "Writer threads, 1..16 (default 2)"},
          memoryLimitOption(),
          quietOption(),
      }),
  });
  cli::ParsedArgs args;
  auto usage = [](const std::string& e) {
    printError("turntable: " + e);
    return kExitUsage;
  };
  if (auto e = cli::parseArgs(specs, argv, args); !e.empty()) return usage(e);
  if (args.has("help")) {
    std::printf("usage: eyetooth turntable -o PATTERN [--frames N | --range A-B] [--turn WHAT] [options]\n"
                "       eyetooth turntable --frames N --task K --frames-per-task C -o PATTERN [options]  (a farm task)\n"
                "       eyetooth turntable --merge DIR [--mp4 FILE]  (after the farm's tasks)\n\n"
                "Renders the look turning into a frame sequence (EXR layers and/or PNG/JPEG), atomically,\n"
                "with a manifest beside the frames. Ctrl+C stops after the frames in flight (exit 130);\n"
                "--resume finishes the set. docs/TURNTABLE.md.\n\n%s",
                cli::formatOptions(specs).c_str());
    return kExitOk;
  }

  if (args.has("merge")) return mergeFragments(args);

  TurntableSettings s;
  s.outputs = args.all("out");
  if (s.outputs.empty()) return usage("no output given: --out PATTERN, e.g. --out out/frame_####.exr");
  bool haveFrames = args.has("frames");
  if (haveFrames)
    if (auto e = parseFrameCount(args.get("frames"), s.frames); !e.empty()) return usage(e);
  if (args.has("task") || args.has("frames-per-task")) {
    if (!args.has("task") || !args.has("frames-per-task") || !haveFrames)
      return usage("--task and --frames-per-task go together, with --frames N (the whole sequence's length)");
    if (args.has("range")) return usage("give --range or --task, not both");
    int task = 0, perTask = 0;
    if (auto e = cli::parseInteger("task", args.get("task"), 1, kMaxFrameNumber, task); !e.empty()) return usage(e);
    if (auto e = cli::parseInteger("frames-per-task", args.get("frames-per-task"), 1, kMaxFrameNumber, perTask);
        !e.empty())
      return usage(e);
    if (auto e = taskFrameRange(s.frames, perTask, task, s.range); !e.empty()) return usage(e);
  } else if (args.has("range")) {
    if (auto e = parseFrameRange(args.get("range"), s.range); !e.empty()) return usage(e);
    if (!haveFrames) s.frames = s.range.last;
  } else {
    s.range = {1, s.frames};
  }
  for (const std::string& b : args.all("blendshape")) {
    BlendshapeRamp r;
    if (auto e = parseBlendshapeRamp(b, r); !e.empty()) return usage(e);
    s.blendshapes.push_back(r);
  }
  if (args.has("turn") && !parseTurnTarget(args.get("turn"), s.turn))
    return usage("--turn '" + args.get("turn") + "' is not one of model, environment, light, camera");
  if (args.has("angle"))
    if (auto e = cli::parseReal("angle", args.get("angle"), -kMaxTurnAngleDeg, kMaxTurnAngleDeg, s.angleDeg);
        !e.empty())
      return usage(e);
  if (args.has("axis")) {
    const std::string a = args.get("axis");
    if (a != "x" && a != "y" && a != "z") return usage("--axis '" + a + "' is not one of x, y, z");
    s.axis = a[0];
  }
  if (args.has("direction")) {
    const std::string d = args.get("direction");
    if (d != "cw" && d != "ccw") return usage("--direction '" + d + "' is not one of cw, ccw");
    s.clockwise = d == "cw";
  }
  if (auto e = cli::parseSize(args.get("size", "1280x720"), kMaxImageDim, s.width, s.height); !e.empty())
    return usage(e);
  if (auto e = supersampleFromArgs(args, s.supersample); !e.empty()) return usage(e);
  s.transparent = args.has("transparent");
  s.compression = args.get("compression", "zip");
  s.aovs = args.get("aovs", "all");
  s.cryptomatte = args.has("cryptomatte");
  if (args.has("pupil")) {
    const std::string m = args.get("pupil");
    if (m != "settle" && m != "animate") return usage("--pupil '" + m + "' is not one of settle, animate");
    s.pupil = m == "settle" ? PupilMode::Settle : PupilMode::Animate;
  }
  if (args.has("fps"))
    if (auto e = cli::parseReal("fps", args.get("fps"), 0, kMaxFps, s.fps, true); !e.empty()) return usage(e);
  if (args.has("writers"))
    if (auto e = cli::parseInteger("writers", args.get("writers"), 1, kMaxWriterThreads, s.writerThreads); !e.empty())
      return usage(e);
  s.memoryLimit = args.get("memory-limit");
  s.manifestPath = args.get("manifest");
  s.resume = args.has("resume");
  s.overwrite = args.has("overwrite");
  s.async = !args.has("no-async");
  const bool quiet = args.has("quiet"), verbose = args.has("verbose");

  Look look;
  if (auto e = lookFromArgs(args, look); !e.empty()) return usage(e);
  const std::pair<const char*, P> cameraFlags[] = {
      {"camera-position", P::camera_position}, {"camera-target", P::camera_target}, {"fov", P::camera_fov}};
  for (auto& [flag, id] : cameraFlags) {
    if (!args.has(flag)) continue;
    ParamValue v = look[id];
    if (auto e = parseParamValue(id, args.get(flag), v); !e.empty())
      return usage(std::string("--") + flag + ": " + e);
    look[id] = v;
  }
  HeadlessOptions gl;
  if (auto e = glFromArgs(args, gl); !e.empty()) return usage(e);

  // Everything that can be refused is refused before a GL context exists.
  const std::string mp4 = args.get("mp4");
  std::string ffmpeg;
  const FramePattern* mp4Source = nullptr;
  std::vector<FramePattern> patterns(s.outputs.size());
  for (size_t i = 0; i < s.outputs.size(); ++i)
    if (patterns[i].parse(s.outputs[i]).empty() && isDisplayKind(imageFileKindFor(patterns[i].expand(1))) && !mp4Source)
      mp4Source = &patterns[i];
  if (!mp4.empty()) {
    if (fs::path(mp4).extension() != ".mp4") return usage("--mp4 '" + mp4 + "': the file name must end in .mp4");
    if (isPartialRange(s))
      return usage("--mp4 with frames " + std::to_string(s.range.first) + "-" + std::to_string(s.range.last) + " of " +
                   std::to_string(s.frames) + ": a farm task renders part of the sequence; encode the movie when "
                   "merging (turntable --merge DIR --mp4 FILE)");
    if (!mp4Source) return usage("--mp4 needs a .png or .jpg --out pattern: ffmpeg encodes the tone-mapped frames");
    ffmpeg = findFfmpeg();
    if (ffmpeg.empty())
      return usage("--mp4: ffmpeg was not found on PATH; install it (e.g. apt install ffmpeg) or leave out --mp4");
    if (fs::exists(mp4) && !s.overwrite && !s.resume)
      return usage("'" + mp4 + "' already exists: use --resume or --overwrite to encode it again");
    if (auto e = makeOutputFolder(mp4); !e.empty()) return usage("--mp4: " + e);  // made, as the frames' folders
  }

  if (auto e = checkTurntableOutputs(s); !e.empty()) return usage(e);
  if (const std::string w = lossyDataWarning(s); !w.empty()) std::fprintf(stderr, "eyetooth: warning: %s\n", w.c_str());

  TurntableExporter::ManifestInfo info;
  info.commandLine = argv;
  info.commandLine.insert(info.commandLine.begin(), {"eyetooth", "turntable"});
  if (args.has("preset")) {
    info.presetPath = args.get("preset");
    try {
      info.presetHash = fnv1a64Hex(readFile(info.presetPath));
    } catch (const std::exception&) {
    }
  }

  struct sigaction sa = {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);

  int rc = kExitOk;
  try {
    auto context = createHeadlessContext(gl);
    const GlInfo gi = queryGlInfo();
    info.glVendor = gi.vendor;
    info.glRenderer = gi.renderer;
    info.glVersion = gi.version;
    info.glPlatform = context->platform();
    if (verbose)
      std::fprintf(stderr, "eyetooth: GL %s | %s | %s (%s)\n", gi.vendor.c_str(), gi.renderer.c_str(),
                   gi.version.c_str(), info.glPlatform.c_str());
    ShaderLibrary shaders(ShaderSources::fromEnvironment());
    Renderer renderer(shaders);
    // Load the environment now: a bad env.path must stop the run before the first frame,
    // not after a sequence rendered with the fallback studio.
    renderer.environment().update(shaders, look);
    if (!renderer.environment().error().empty()) throw std::runtime_error(renderer.environment().error());
    if (!renderer.environment().warning().empty())
      std::fprintf(stderr, "eyetooth: warning: %s\n", renderer.environment().warning().c_str());
    const SceneParts& parts = renderer.sceneParts(look);  // loads the head now: a bad mesh stops the run here
    if (parts.unitsNote.find("guessed") != std::string::npos && !quiet)
      std::fprintf(stderr, "eyetooth: %s\n", parts.unitsNote.c_str());
    for (const std::string& w : parts.warnings) std::fprintf(stderr, "eyetooth: warning: %s\n", w.c_str());
    if (const std::string view = viewFromArgs(args); !view.empty())
      if (auto e = applyView(parts, view, float(s.width) / float(s.height), look); !e.empty()) return usage("--view: " + e);
    TurntableExporter ex(renderer, look, s);
    if (auto e = ex.checkOutputs(); !e.empty()) return usage(e);
    if (auto e = ex.prepare(); !e.empty()) return usage(e);
    const bool tty = isatty(2) != 0;
    if (!quiet && ex.progress().skipped > 0)
      std::fprintf(stderr, "eyetooth: turntable: resuming: %d of %d frames already complete\n", ex.progress().skipped,
                   ex.progress().total);
    const std::string err = ex.run(&g_cancel, [&](const ExportProgress& p) {
      if (!quiet) printProgress(p, tty);
    });
    if (tty && !quiet && ex.progress().done < ex.progress().total) std::fprintf(stderr, "\n");
    const EnvironmentGpu& env = renderer.environment();
    info.status = !err.empty() ? "failed" : ex.cancelled() ? "interrupted" : "complete";
    info.error = err;
    ex.writeManifest(info);
    if (!err.empty()) throw std::runtime_error(err);
    if (ex.cancelled()) {
      const int sig = g_signal ? int(g_signal) : SIGINT;
      printError("turntable: interrupted (" + std::string(sig == SIGTERM ? "SIGTERM" : "SIGINT") + ") after " +
                 std::to_string(ex.progress().done) + " of " + std::to_string(ex.progress().total) +
                 " frames; no partial frame was kept; run again with --resume to finish");
      return 128 + sig;
    }
    if (verbose && env.valid())
      std::fprintf(stderr, "eyetooth: environment %s: prefilter %.1f ms\n", env.sourceName().c_str(),
                   env.timing().totalMs());
    if (!mp4.empty()) {
      encodeMp4(ffmpeg, *mp4Source, s.range, s.fps, mp4);
    }
    if (!quiet) {
      std::printf("wrote %d frames (%d kept) of %s (%dx%d), manifest %s\n", ex.progress().written,
                  ex.progress().skipped, s.outputs[0].c_str(), s.width, s.height, ex.manifestPath().c_str());
      if (!mp4.empty()) std::printf("wrote %s\n", mp4.c_str());
    }
  } catch (const std::exception& e) {
    printError(std::string("turntable: ") + e.what());
    rc = kExitFailure;
  }
  return rc;
}

}  // namespace eyetooth
