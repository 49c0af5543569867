// Real mouse and keyboard input for scripts and tests, fed to ImGui through
// its 1.86 legacy io (io.MousePos, io.MouseDown[], io.KeysDown[] with GLFW key
// codes) after the GLFW backend's NewFrame and before ImGui::NewFrame, so the
// widgets see exactly what a person's input would give them.
#pragma once
#include <deque>
#include <string>

namespace eyetooth::editor {

struct EditorState;

constexpr int kTargetViewport = -2;  // InputFrame::target: the viewport's centre

struct InputFrame {
  int target = -1;           // int(P): that parameter's widget; kTargetViewport; -1: keep the position
  float dx = 0, dy = 0;      // pixels from the target's centre
  bool mouse[3] = {false, false, false};  // left, right, middle held
  int key = -1;              // GLFW key code held this frame, -1: none
  bool ctrl = false, shift = false, alt = false;
};

struct InputInjector {
  std::deque<InputFrame> frames;
  float lastX = -1.0f, lastY = -1.0f;  // the last injected mouse position
  bool busy() const { return !frames.empty(); }
  // Applies the next frame's input; call between ImGui_ImplGlfw_NewFrame and ImGui::NewFrame.
  void apply(const EditorState& s);
};

// Queues a left-button drag of `dx, dy` pixels starting at the target's
// centre (a parameter's widget or the viewport), over several frames.
void queueDrag(InputInjector& in, int target, float dx, float dy);
// Queues a click (press and release) at the target's centre, Alt held when `alt`.
void queueClick(InputInjector& in, int target, bool alt = false);
// Queues a key press such as "ctrl+z", "ctrl+shift+z", "f12"; returns an
// error for an unknown key name.
std::string queueKey(InputInjector& in, const std::string& combo);

}  // namespace eyetooth::editor
