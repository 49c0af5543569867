// The editor's shell: window, ImGui, renderer, event loop (init / frame /
// cleanup). `eyetooth edit` parses its arguments into EditorOptions.
#pragma once
#include <string>
#include <vector>

#include "app/editor/script.h"

namespace eyetooth::editor {

struct EditorOptions {
  std::string presetPath;              // "" = defaults
  std::vector<std::string> overrides;  // "group.field=value", applied as one edit
  std::vector<ScriptAction> script;    // run one action per frame
  std::string scriptName;              // for messages
  bool noConfig = false;               // no ini file read or written (tests)
  int width = 0, height = 0;           // window size override; 0 = remembered
  bool verbose = false;
  bool shaderWarmup = true;            // false: --no-shader-warmup (app/editor/shader_warmup.h)
  std::string frameLogPath;            // --frame-log: frame times written here at exit (frame_log.h)
};

// Returns the process exit code: 0, 1 (a script action failed, no window), 2
// (bad preset or override).
int runEditor(const EditorOptions& options);

}  // namespace eyetooth::editor
