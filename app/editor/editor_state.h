// Everything the editor's panels read and write, as plain data. Panels are
// functions of this state (no class owns the UI); GL resources live in
// ViewportRenderers (viewport.h).
#pragma once
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "app/editor/resolution_gate.h"
#include "app/editor/bake_job.h"
#include "app/editor/curve_widget.h"
#include "app/editor/document.h"
#include "app/editor/editor_settings.h"
#include "app/editor/file_browser.h"
#include "app/editor/frame_log.h"
#include "app/editor/input_injection.h"
#include "render/core/scene_parts.h"

namespace eyetooth::editor {

enum class ViewMode { A, Split, Difference };

// What B is: a look rendered by the second raster renderer, or the path-traced reference of A's
// look (app/editor/reference_view.h).
enum class BSource { Look, Reference };

// The Reference view's settings, and its job's progress as of this frame (for the toolbar, the
// split's label and scripts).
struct ReferenceView {
  int brdf = 0;              // PathSettings::Brdf: 0 physical, 1 spec
  int targetSpp = 256;       // samples per pixel to stop at
  float scale = 0.5f;        // traced size / the viewport's pixel size (longer side at most 1024)
  bool restarting = false;   // the look changed: the shown image is an older look's
  bool done = false;
  bool paused = false;       // the viewport shows A only: no samples are added meanwhile
  int samples = 0;           // of the current look (0 while restarting)
  int shownSamples = 0;      // of the image on screen
  int width = 0, height = 0;
  int runs = 0;              // traces started (each restart adds one)
  double raysPerSecond = 0.0, passFraction = 0.0;
  std::string error;
  bool savedHasB = false;    // B before the reference replaced it (back when it is turned off)
  std::string savedLabel;
};

struct CompareState {
  bool hasB = false;
  BSource bSource = BSource::Look;
  Look b;                    // B when bSource is Look
  std::string bLabel;        // "snapshot", the preset's file name, or "reference"
  ReferenceView reference;
  ViewMode mode = ViewMode::A;
  float split = 0.5f;        // divider position, fraction of the viewport width
  float diffGain = 4.0f;     // difference view amplification
};

// What waits for the "unsaved changes" prompt.
struct PendingAction {
  enum Kind { None, Open, New, Quit } kind = None;
  std::string path;          // Open
};

// The turntable export dialog: settings, a start/cancel request, and the progress
// mirrored from the exporter each frame (app/editor/export_dialog.h).
struct ExportJob {
  bool dialogOpen = false;
  // What `eyetooth turntable` offers, with its defaults (docs/TURNTABLE.md).
  std::string pattern = "out/turntable_####.png";  // --out: .png/.jpg tone-mapped, .exr layers
  std::string pattern2;                             // a second --out ("" none), e.g. the EXR beside PNGs
  int frames = 24, width = 640, height = 360;
  int turn = 0;                 // TurnTarget: model, environment, light, camera
  float angleDeg = 360.0f;
  int supersample = 1;
  bool transparent = false;     // --transparent
  bool aovLayers = true;        // --aovs all (true) or none, for .exr outputs
  bool cryptomatte = false;     // --cryptomatte (needs the AOV layers)
  int compression = 0;          // index into exportCompressions()
  int pupil = 0;                // PupilMode: settle, animate
  float fps = 24.0f;            // --fps (pupil animation, MP4)
  std::string mp4;              // --mp4 ("" none): encoded from the PNG/JPEG frames after them
  // Existing files are never replaced without asking: Start finds them and asks; the answer
  // (overwrite or resume) holds for that one start.
  std::string existing;         // the first existing file when the question is open, else ""
  bool overwrite = false, resume = false;
  bool start = false, cancel = false;  // requests
  bool running = false;
  bool encoding = false;        // ffmpeg is writing the MP4 (in the background)
  int done = 0, total = 0;
  double rate = 0.0, etaS = -1.0;  // progress: frames a second, seconds left
  std::string status;
  bool statusIsError = false;
};
const std::vector<std::string>& exportCompressions();  // zip (default), piz, dwaa, ...

// The scene of the current look as the viewport's renderer last built it, and what the
// Parts and Blendshapes panels keep between frames (app/editor/scene_actions.h).
struct SceneState {
  bool built = false;          // `parts` holds a successful build
  SceneParts parts;            // a copy of the last successful build
  Look builtFrom;              // the look it was built from: the last good scene
  Look checked;                // the look last given to the builder (good or not)
  bool checkedAny = false;
  std::vector<std::string> warnings;           // the scene's and its textures' warnings
  std::vector<glm::vec3> boundsMin, boundsMax; // per part, world (the selection outline)
  std::map<std::string, ShadingModel> mapped;  // a part's model without the preset's override
  std::string selected;        // part name, "" none
  bool revealSelected = false; // the Parts panel shows the selected row once
  std::string isolated;        // the part the Parts panel isolated, "" none
  std::map<std::string, int> isolateRestore;   // each part's visible override before isolating
  bool frameOnLoad = false;    // frame the face after the next successful build (a mesh opened)
  bool frameKeepsClean = false;  // ... without making the document dirty (`eyetooth edit F.obj`)
  bool frameAmends = false;    // ... as part of the open's undo step (false: the open changed nothing)
  std::string opening;         // the mesh or preset being opened, for messages
  std::string loadingMesh;     // the mesh file being imported on the worker ("" none): syncScene
  std::optional<Document> fallback;  // restored when the next build fails (a preset opened)
  std::string error;           // the last build failure, one line ("" after a good build)
  bool pickMode = false;       // a plain click in the viewport selects the part under it
  float aspect = 1.0f;         // the viewport's width / height (views)
  glm::vec2 lastPick{-1.0f};   // where the last pick was (pixels): clicking there again cycles
  bool pressPicks = false;     // the viewport press in progress selects if it ends without a drag
  bool pressMoved = false;     // ... it has become a drag (orbit)
  std::string blendshapeFilter;  // the Blendshapes panel's filter box
};

struct EditorState {
  Document doc;
  CompareState compare;
  SceneState scene;
  ExportJob exportJob;
  bool resolutionGate = false;          // View > Resolution gate: the export's frame over the viewport
  GateLayout gate;                      // this frame's gate (identity when off)
  BakeJob bakeJob;                      // the Virtual Light Stage (app/editor/bake_job.h)
  EditorSettings settings;
  FileBrowser browser;
  PendingAction pending;
  bool confirmRequested = false;        // open the unsaved-changes prompt
  std::string errorTitle, errorText;    // a modal with one line per problem
  std::string message;                  // status line, last event
  bool messageIsError = false;
  std::string screenshotPath;           // written after this frame's viewport render
  std::string windowShotPath;           // the whole window (docs, tests), read before the swap
  bool quit = false;
  bool noConfig = false;                // tests: no ini read or written
  std::string sourceDir;                // the source tree (for presets/), may be ""
  std::map<int, CurveWidgetState> curves;  // per Curve parameter
  int hoveredPathParam = -1;            // a Path widget under the mouse (drop target)
  std::string hoveredSlotPart, hoveredSlot;  // a part's texture slot under the mouse (drop target)
  // Where widgets were drawn last frame (x0, y0, x1, y1 in pixels), for injected input.
  std::map<int, glm::vec4> widgetRects;  // by int(P)
  glm::vec4 viewportRect{0.0f};
  int revealParam = -1;                  // scroll the panel to this parameter (int(P)) once
  std::string paramFilter;               // the panel's filter box
  double wheelGestureEnd = 0.0;          // ImGui time until which wheel zooming is one gesture
  double scriptResumeTime = 0.0;         // ImGui time before which the script waits (`sleep`)
  bool scriptWaitsForJob = false;        // this frame's action waits for a background job (`wait-reference`)
  // The viewport has no image of the current scene yet: a mesh import, its textures being read, or
  // the warm-up frame's steps (app/editor/viewport.cpp; the script's `wait-scene`).
  bool viewportLoading = true;
  std::string shaderError;               // ShaderLibrary::lastError() as of this frame
  InputInjector input;
  FrameLog frameLog;                     // every frame's time under the script's `mark` (--frame-log)
  bool showCurveSandbox = false;
  Curve sandboxCurve{{0.0f, 0.0f}, {0.4f, 0.7f}, {1.0f, 1.0f}};
};

}  // namespace eyetooth::editor
