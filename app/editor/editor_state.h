// Everything the editor's panels read and write, as plain data. Panels are
// functions of this state (no class owns the UI); GL resources live in
// ViewportRenderers (viewport.h).
#pragma once
#include <glm/vec4.hpp>
#include <map>
#include <string>
#include <vector>

#include "app/editor/curve_widget.h"
#include "app/editor/document.h"
#include "app/editor/editor_settings.h"
#include "app/editor/file_browser.h"
#include "app/editor/input_injection.h"

namespace eyetooth::editor {

enum class ViewMode { A, Split, Difference };

struct CompareState {
  bool hasB = false;
  Look b;
  std::string bLabel;        // "snapshot" or the preset's file name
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
  std::string pattern = "out/turntable_####.png";
  int frames = 24, width = 640, height = 360;
  int turn = 0;                 // TurnTarget: model, environment, light, camera
  float angleDeg = 360.0f;
  int supersample = 1;
  bool overwrite = true;
  bool start = false, cancel = false;  // requests
  bool running = false;
  int done = 0, total = 0;
  double fps = 0.0, etaS = -1.0;
  std::string status;
  bool statusIsError = false;
};

struct EditorState {
  Document doc;
  CompareState compare;
  ExportJob exportJob;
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
  // Where widgets were drawn last frame (x0, y0, x1, y1 in pixels), for injected input.
  std::map<int, glm::vec4> widgetRects;  // by int(P)
  glm::vec4 viewportRect{0.0f};
  int revealParam = -1;
  std::string paramFilter;               // the panel's filter box
  double wheelGestureEnd = 0.0;
  double scriptResumeTime = 0.0;         // ImGui time before which the script waits (`sleep`)
  std::string shaderError;               // ShaderLibrary::lastError() as of this frame          // ImGui time until which wheel zooming is one gesture                  // scroll the panel to this parameter (int(P)) once
  InputInjector input;
  bool showCurveSandbox = false;
  Curve sandboxCurve{{0.0f, 0.0f}, {0.4f, 0.7f}, {1.0f, 1.0f}};
};

}  // namespace eyetooth::editor
