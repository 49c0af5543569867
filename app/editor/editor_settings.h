// What the editor remembers between runs: window geometry, the panel split and
// ImGui's own window layout, all in one ini file under the user's config
// directory ($XDG_CONFIG_HOME/eyetooth, default ~/.config/eyetooth), never in
// the working directory.
#pragma once
#include <string>

#include "app/editor/glfw_context.h"

namespace eyetooth::editor {

struct EditorSettings {
  WindowGeometry window;
  float panelWidth = 430.0f;  // pixels: the parameter panel on the right
  std::string lastDir;        // where the file browser opens
};

// $XDG_CONFIG_HOME/eyetooth, else $HOME/.config/eyetooth; "" when neither is set.
std::string configDirectory();

// Registers the "[Eyetooth][State]" ini section on the current ImGui context;
// it reads into and writes from `settings`, which must outlive the context.
void registerSettingsHandler(EditorSettings& settings);

}  // namespace eyetooth::editor
