// What a turntable export does, independent of GL: what turns and how far, which
// frames, the image size and the outputs. frameLook() is the whole animation: frame f
// of N shows the base look turned by angle·(f-1)/N, so at 360° frame N+1 equals frame 1.
// docs/TURNTABLE.md.
#pragma once
#include <string>
#include <vector>

#include "app/export/frame_pattern.h"
#include "render/core/params.h"

namespace eyetooth {

enum class TurnTarget {
  Model,        // scene.rotation_y (about +y only)
  Environment,  // env.rotation (about +y only)
  Light,        // light0.position rotated about the axis through the origin
  Camera,       // camera.position orbits camera.target about the axis through the target
};
const char* turnTargetName(TurnTarget t);
bool parseTurnTarget(const std::string& s, TurnTarget& out);

// How the pupil behaves over the frames. Both are deterministic and independent of
// which frames a run renders (--range, --resume): Animate replays the pupil from frame 1.
enum class PupilMode {
  Settle,   // every frame shows the pupil settled for its own light (default)
  Animate,  // settled at frame 1, then adapts by dt = 1/fps per frame
};
const char* pupilModeName(PupilMode m);

// A blendshape animated over the turntable: weight `from` at frame 1 to `to` at frame N
// (e.g. a slow smile: mouthSmile_L=0:0.8), linear in the frame number.
struct BlendshapeRamp {
  std::string name;
  float from = 0.0f, to = 1.0f;
};
// "NAME=FROM:TO" (or "NAME=W" for a constant); "" or a one-line error.
std::string parseBlendshapeRamp(const std::string& text, BlendshapeRamp& out);

// The limits validateSettings() holds a turntable to (the CLI checks its options against them).
constexpr double kMaxTurnAngleDeg = 36000.0;  // |angle|: a hundred turns
constexpr double kMaxFps = 1000.0;            // fps in (0, kMaxFps]
constexpr int kMaxWriterThreads = 16;

struct TurntableSettings {
  TurnTarget turn = TurnTarget::Model;
  double angleDeg = 360.0;  // total turn over `frames` frames; any finite value
  char axis = 'y';          // 'x' | 'y' | 'z'
  bool clockwise = false;   // seen looking down the axis from its + end (ccw = right-hand rule)
  int frames = 120;         // N: the turn is divided into N steps
  FrameRange range{1, 120};  // frames rendered, 1-based inclusive; last may exceed N
  int width = 1280, height = 720;  // output pixels
  int supersample = 1;              // 1..4: render at s·w × s·h and filter down
  bool transparent = false;         // background black with alpha 0 (alpha = coverage)
  std::vector<std::string> outputs;  // frame patterns; extension picks EXR / PNG / JPEG
  std::string compression = "zip";   // EXR compression
  std::string aovs = "all";          // EXR layers beside the beauty: all, none or a list (parseAovList)
  bool cryptomatte = false;          // CryptoMaterial layers in EXR outputs (needs the material AOV)
  PupilMode pupil = PupilMode::Settle;
  double fps = 24.0;                 // pupil dt in Animate mode, MP4 frame rate
  std::string manifestPath;          // "" = derived from the first output (manifestPathFor)
  bool resume = false, overwrite = false;
  bool async = true;        // PBO readback + writer threads; false: read and write inline
  int writerThreads = 2;    // 1..16
  std::vector<BlendshapeRamp> blendshapes;  // animated weights (--blendshape)
  std::string memoryLimit;  // --memory-limit ("8G", "50%"); "" = $EYETOOTH_MEMORY_LIMIT or 3/4 of RAM
};

// Checks ranges and combinations; "" or a one-line error.
std::string validateSettings(const TurntableSettings& s);

// "" or a one-line warning when EXR outputs would hold data layers (normal, depth, material)
// whose values the compression changes (alteredDataChannels: dwaa, dwab, pxr24, b44), naming
// them and the lossless choices. `turntable` prints it, the editor's export dialog shows it.
std::string lossyDataWarning(const TurntableSettings& s);

// Turn of frame f (1-based), degrees in [0, 360) after wrapping, signed by direction.
double frameAngleDeg(const TurntableSettings& s, int frame);
// The base look turned for frame f. Pure: same input, bit-identical look.
Look frameLook(const Look& base, const TurntableSettings& s, int frame);

// "out/frame_####.exr" -> "out/frame.manifest.json" (token and trailing "._-" dropped).
std::string manifestPathFor(const FramePattern& firstOutput);

// A run that renders part of the sequence (a render-farm task): it writes a manifest fragment
// beside the frames, and `eyetooth turntable --merge` later writes the whole manifest.
bool isPartialRange(const TurntableSettings& s);
// "out/frame_####.exr", 31-60 -> "out/frame.manifest.0031-0060.json" (the numbers padded to 4,
// or to the pattern's padding when wider, so fragments sort by their first frame).
std::string fragmentManifestPathFor(const FramePattern& firstOutput, const FrameRange& range);
// The manifest a run writes: --manifest, else the fragment of a partial range, else the whole one.
std::string turntableManifestPath(const TurntableSettings& s, const FramePattern& firstOutput);
// Task `task` (1-based) of a sequence of `frames` cut into chunks of `perTask` frames, as a
// render-farm array job numbers them: frames (task-1)*perTask+1 .. min(task*perTask, frames).
// "" or a one-line error (e.g. a task past the last chunk, naming how many tasks there are).
std::string taskFrameRange(int frames, int perTask, int task, FrameRange& out);

// FNV-1a 64-bit of bytes, as 16 hex digits (content hashes in the manifest).
std::string fnv1a64Hex(const std::string& bytes);
// Hash of everything that decides the pixels: the look and the turn, size, filter, pupil.
std::string pixelSettingsHash(const Look& base, const TurntableSettings& s);

}  // namespace eyetooth
