#include "app/editor/editor_settings.h"

#include <imgui.h>
#include <imgui_internal.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace eyetooth::editor {

std::string configDirectory() {
  if (const char* x = std::getenv("XDG_CONFIG_HOME"); x && *x) return std::string(x) + "/eyetooth";
  if (const char* h = std::getenv("HOME"); h && *h) return std::string(h) + "/.config/eyetooth";
  return "";
}

namespace {

void* readOpen(ImGuiContext*, ImGuiSettingsHandler* h, const char* name) {
  return std::strcmp(name, "State") == 0 ? h->UserData : nullptr;
}

void readLine(ImGuiContext*, ImGuiSettingsHandler*, void* entry, const char* line) {
  auto& s = *static_cast<EditorSettings*>(entry);
  int a, b;
  float f;
  if (std::sscanf(line, "WindowPos=%d,%d", &a, &b) == 2) {
    s.window.x = a;
    s.window.y = b;
  } else if (std::sscanf(line, "WindowSize=%d,%d", &a, &b) == 2) {
    // Tiny or absurd sizes come from broken files; keep the default then.
    if (a >= 320 && b >= 240 && a <= 16384 && b <= 16384) {
      s.window.width = a;
      s.window.height = b;
    }
  } else if (std::sscanf(line, "Maximized=%d", &a) == 1) {
    s.window.maximized = a != 0;
  } else if (std::sscanf(line, "PanelWidth=%f", &f) == 1) {
    if (f >= 200.0f && f <= 4000.0f) s.panelWidth = f;
  } else if (std::strncmp(line, "LastDir=", 8) == 0) {
    s.lastDir = line + 8;
  }
}

void writeAll(ImGuiContext*, ImGuiSettingsHandler* h, ImGuiTextBuffer* buf) {
  const auto& s = *static_cast<const EditorSettings*>(h->UserData);
  buf->appendf("[%s][State]\n", h->TypeName);
  buf->appendf("WindowPos=%d,%d\n", s.window.x, s.window.y);
  buf->appendf("WindowSize=%d,%d\n", s.window.width, s.window.height);
  buf->appendf("Maximized=%d\n", s.window.maximized ? 1 : 0);
  buf->appendf("PanelWidth=%.0f\n", s.panelWidth);
  if (!s.lastDir.empty()) buf->appendf("LastDir=%s\n", s.lastDir.c_str());
  buf->append("\n");
}

}  // namespace

void registerSettingsHandler(EditorSettings& settings) {
  ImGuiSettingsHandler h;
  h.TypeName = "Eyetooth";
  h.TypeHash = ImHashStr("Eyetooth");
  h.ReadOpenFn = readOpen;
  h.ReadLineFn = readLine;
  h.WriteAllFn = writeAll;
  h.UserData = &settings;
  ImGui::GetCurrentContext()->SettingsHandlers.push_back(h);
}

}  // namespace eyetooth::editor
