#include "app/editor/input_injection.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cctype>
#include <sstream>

#include "app/editor/editor_state.h"

namespace eyetooth::editor {

namespace {
constexpr int kDragSteps = 6;  // frames of motion: several MouseDelta updates, like a real drag

int keyCode(const std::string& name) {
  if (name.size() == 1 && std::isalpha(static_cast<unsigned char>(name[0])))
    return GLFW_KEY_A + (std::toupper(static_cast<unsigned char>(name[0])) - 'A');
  if (name.size() == 1 && std::isdigit(static_cast<unsigned char>(name[0]))) return GLFW_KEY_0 + (name[0] - '0');
  if (name.size() >= 2 && name[0] == 'f') {
    const int n = std::atoi(name.c_str() + 1);
    if (n >= 1 && n <= 25) return GLFW_KEY_F1 + n - 1;
  }
  if (name == "delete") return GLFW_KEY_DELETE;
  if (name == "enter") return GLFW_KEY_ENTER;
  if (name == "escape") return GLFW_KEY_ESCAPE;
  return -1;
}
}  // namespace

void InputInjector::apply(const EditorState& s) {
  if (frames.empty()) return;
  const InputFrame f = frames.front();
  frames.pop_front();
  ImGuiIO& io = ImGui::GetIO();
  glm::vec4 r(0.0f);
  bool havePos = false;
  if (f.target == kTargetViewport) {
    r = s.viewportRect;
    havePos = true;
  } else if (f.target >= 0) {
    auto it = s.widgetRects.find(f.target);
    if (it != s.widgetRects.end()) {
      r = it->second;
      havePos = true;
    }
  }
  if (havePos) {
    lastX = (r.x + r.z) * 0.5f + f.dx;
    lastY = (r.y + r.w) * 0.5f + f.dy;
  }
  // The backend wrote the real cursor; injected input replaces it while it runs.
  if (lastX >= 0.0f) io.MousePos = ImVec2(lastX, lastY);
  for (int b = 0; b < 3; ++b) io.MouseDown[b] = f.mouse[b];
  // Keys: the backend only writes io.KeysDown from callbacks, so what is set here holds until changed.
  for (int k : {GLFW_KEY_LEFT_CONTROL, GLFW_KEY_LEFT_SHIFT, GLFW_KEY_LEFT_ALT}) io.KeysDown[k] = false;
  for (int k = GLFW_KEY_0; k <= GLFW_KEY_F25; ++k) io.KeysDown[k] = false;
  if (f.key >= 0) io.KeysDown[f.key] = true;
  io.KeysDown[GLFW_KEY_LEFT_CONTROL] = f.ctrl;
  io.KeysDown[GLFW_KEY_LEFT_SHIFT] = f.shift;
  io.KeysDown[GLFW_KEY_LEFT_ALT] = f.alt;
  io.KeyCtrl = f.ctrl;
  io.KeyShift = f.shift;
  io.KeyAlt = f.alt;
}

void queueDrag(InputInjector& in, int target, float dx, float dy) {
  InputFrame hover;
  hover.target = target;
  in.frames.push_back(hover);  // hover first: ImGui needs the item hovered before the press
  InputFrame press = hover;
  press.mouse[0] = true;
  in.frames.push_back(press);
  for (int i = 1; i <= kDragSteps; ++i) {
    InputFrame move = press;
    move.dx = dx * i / kDragSteps;
    move.dy = dy * i / kDragSteps;
    in.frames.push_back(move);
  }
  InputFrame release = in.frames.back();
  release.mouse[0] = false;
  in.frames.push_back(release);
  in.frames.push_back(release);
}

void queueClick(InputInjector& in, int target, bool alt) {
  InputFrame hover;
  hover.target = target;
  hover.alt = alt;
  in.frames.push_back(hover);
  InputFrame press = hover;
  press.mouse[0] = true;
  in.frames.push_back(press);
  in.frames.push_back(hover);
  in.frames.push_back(hover);
}

std::string queueKey(InputInjector& in, const std::string& combo) {
  InputFrame f;
  std::istringstream parts(combo);
  for (std::string p; std::getline(parts, p, '+');) {
    for (auto& c : p) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (p == "ctrl") f.ctrl = true;
    else if (p == "shift") f.shift = true;
    else if (p == "alt") f.alt = true;
    else if ((f.key = keyCode(p)) < 0) return "unknown key '" + p + "'";
  }
  if (f.key < 0) return "no key in '" + combo + "'";
  InputFrame mods = f;
  mods.key = -1;
  in.frames.push_back(mods);  // modifiers down first, as a keyboard delivers them
  in.frames.push_back(f);
  in.frames.push_back(InputFrame());
  return "";
}

}  // namespace eyetooth::editor
