// One frame of the editor's UI: menu bar, viewport, parameter panel, status
// line and the modal dialogs, laid out to fill the window.
#pragma once
#include <string>

#include "app/editor/editor_state.h"
#include "app/editor/viewport.h"

namespace eyetooth::editor {

struct FrameInfo {
  std::string glRenderer;  // GL_RENDERER
  double frameMs = 0.0;    // smoothed interval between frames
};

void drawEditorUi(EditorState& s, ViewportRenderers& r, const FrameInfo& info);
// Keyboard shortcuts (Ctrl+Z, Ctrl+Shift+Z / Ctrl+Y, Ctrl+S, F12, ...), read
// from ImGui's legacy key state (io.KeysDown indexed by GLFW key codes).
void handleShortcuts(EditorState& s);
// "default.json* - eyetooth" style window title.
std::string windowTitle(const EditorState& s);

}  // namespace eyetooth::editor
