#include "app/editor/editor_ui.h"

#include "app/editor/export_dialog.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <filesystem>

#include "app/editor/editor_actions.h"
#include "app/editor/param_panel.h"
#include "app/editor/parts_panel.h"
#include "app/editor/reference_view.h"
#include "app/editor/scene_actions.h"
#include "render/core/framing.h"
#include "render/gl/shader_program.h"

namespace fs = std::filesystem;

namespace eyetooth::editor {

namespace {

constexpr float kSplitterWidth = 6.0f;  // pixels between viewport and panel
const ImGuiWindowFlags kFixedWindow = ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize |
                                      ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse |
                                      ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus;
// The main windows (viewport, splitter, panel) draw no background of their own: the window is
// cleared to ImGuiCol_WindowBg first (editor_app.cpp), which looks the same, and llvmpipe spares
// blending ~1.4 MP of rectangles a UI frame (the UI's drawing 12.6 -> ~7 ms at 1600×900).
constexpr ImGuiWindowFlags kClearedBackground = ImGuiWindowFlags_NoBackground;

bool modalOpen() { return ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId); }

void menuBar(EditorState& s) {
  if (!ImGui::BeginMainMenuBar()) return;
  Document& doc = s.doc;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("New", "Ctrl+N")) requestNew(s);
    if (ImGui::MenuItem("Open...", "Ctrl+O")) browseOpen(s);
    if (ImGui::BeginMenu("Presets")) {
      for (const std::string& dir : presetDirectories(s)) {
        std::string err;
        ImGui::TextDisabled("%s", dir.c_str());
        for (const DirEntry& e : listDirectory(dir, {".json"}, err))
          if (!e.isDir && ImGui::MenuItem(e.name.c_str())) requestOpen(s, (fs::path(dir) / e.name).string());
      }
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Save", "Ctrl+S")) {
      cancelPending(s);
      savePreset(s);
    }
    if (ImGui::MenuItem("Save As...", "Ctrl+Shift+S")) {
      cancelPending(s);
      saveAs(s);
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Screenshot", "F12")) requestScreenshot(s);
    if (ImGui::MenuItem("Screenshot As...")) {
      openFileBrowser(s.browser, BrowseFor::ScreenshotAs, "Save Screenshot", ".", {".png", ".jpg"}, "screenshot.png",
                      true);
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Export Turntable...")) s.exportJob.dialogOpen = true;
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) requestQuit(s);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    if (ImGui::MenuItem("Undo", "Ctrl+Z", false, doc.history().canUndo())) doc.undo();
    if (ImGui::MenuItem("Redo", "Ctrl+Shift+Z", false, doc.history().canRedo())) doc.redo();
    ImGui::Separator();
    if (ImGui::MenuItem("Reset camera")) doc.resetGroup("camera");
    if (ImGui::MenuItem("Reset all to defaults", nullptr, false, doc.look() != Look())) doc.applyLook(Look());
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    CompareState& c = s.compare;
    if (ImGui::MenuItem("A only", "1", c.mode == ViewMode::A)) c.mode = ViewMode::A;
    if (ImGui::MenuItem("A | B split", "2", c.mode == ViewMode::Split, c.hasB)) c.mode = ViewMode::Split;
    if (ImGui::MenuItem("A - B difference", "3", c.mode == ViewMode::Difference, c.hasB))
      c.mode = ViewMode::Difference;
    ImGui::Separator();
    if (ImGui::MenuItem("Snapshot B", "Ctrl+B")) snapshotB(s);
    if (ImGui::MenuItem("Load B from preset..."))
      openFileBrowser(s.browser, BrowseFor::LoadB, "Load B from preset",
                      s.sourceDir.empty() ? "." : s.sourceDir + "/presets", {".json"});
    bool reference = referenceIsB(c);
    if (ImGui::MenuItem("Reference as B (path traced)", nullptr, &reference)) setReferenceB(s, reference);
    ImGui::Separator();
    if (ImGui::BeginMenu("Camera", s.scene.built)) {
      for (const std::string& v : viewNames())
        if (ImGui::MenuItem(viewLabel(v))) frameView(s, v);
      ImGui::EndMenu();
    }
    ImGui::MenuItem("Pick parts by clicking", nullptr, &s.scene.pickMode);
    ImGui::MenuItem("Resolution gate", nullptr, &s.resolutionGate);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Help")) {
    ImGui::TextDisabled("Viewport: drag orbit, Shift/middle-drag pan, wheel or right-drag zoom");
    ImGui::TextDisabled("Alt+click (or a click in pick mode) selects the part under the cursor; again: the one behind");
    ImGui::TextDisabled("Drop a .json preset to open it, a mesh (.obj .gltf .glb) to load it, an image to set the "
                        "environment map or the texture slot under the mouse");
    ImGui::Separator();
    ImGui::MenuItem("Curve editor sandbox", nullptr, &s.showCurveSandbox);
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
}

void presetsTab(EditorState& s) {
  for (const std::string& dir : presetDirectories(s)) {
    ImGui::TextDisabled("%s", dir.c_str());
    std::string err;
    for (const DirEntry& e : listDirectory(dir, {".json"}, err)) {
      if (e.isDir) continue;
      const std::string path = (fs::path(dir) / e.name).string();
      std::error_code ec;
      const bool current = !s.doc.path().empty() && fs::equivalent(path, s.doc.path(), ec);
      ImGui::PushID(path.c_str());
      if (ImGui::Selectable(e.name.c_str(), current)) requestOpen(s, path);
      if (ImGui::BeginPopupContextItem()) {
        if (ImGui::MenuItem("Open")) requestOpen(s, path);
        if (ImGui::MenuItem("Load as B")) loadB(s, path);
        ImGui::EndPopup();
      }
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s\nClick: open   Right-click: load as B", path.c_str());
      ImGui::PopID();
    }
    if (!err.empty()) ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "%s", err.c_str());
    ImGui::Spacing();
  }
  if (ImGui::Button("Browse...")) browseOpen(s);
}

void historyTab(EditorState& s) {
  Document& doc = s.doc;
  ImGui::BeginDisabled(!doc.history().canUndo());
  if (ImGui::Button("Undo")) doc.undo();
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!doc.history().canRedo());
  if (ImGui::Button("Redo")) doc.redo();
  ImGui::EndDisabled();
  ImGui::Text("%d undo / %d redo steps", int(doc.history().undoSteps()), int(doc.history().redoSteps()));
  ImGui::Separator();
  ImGui::TextDisabled("Changed from the defaults:");
  for (int i = 0; i < kParamCount; ++i)
    if (!doc.look().isDefault(P(i)))
      ImGui::BulletText("%s = %s", paramTable()[i].name.c_str(), formatParamValue(P(i), doc.look()[P(i)]).c_str());
  for (const auto& [name, w] : doc.look().blendshapes)
    if (Look().blendshapes.count(name) == 0 || Look().blendshapes.at(name) != w)
      ImGui::BulletText("blendshapes.%s = %g", name.c_str(), w);
  for (const auto& [name, o] : doc.look().parts) {
    if (!o.model.empty()) ImGui::BulletText("parts.%s.model = %s", name.c_str(), o.model.c_str());
    if (o.visible >= 0) ImGui::BulletText("parts.%s.visible = %s", name.c_str(), o.visible ? "true" : "false");
    for (const auto& [slot, file] : o.textures)
      ImGui::BulletText("parts.%s.textures.%s = %s", name.c_str(), slot.c_str(), file.c_str());
  }
}

void statusBar(EditorState& s, ViewportRenderers& r, const FrameInfo& info, ImVec2 pos, ImVec2 size) {
  ImGui::SetNextWindowPos(pos);
  ImGui::SetNextWindowSize(size);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8, 3));
  ImGui::PushStyleColor(ImGuiCol_WindowBg, ImGui::GetStyleColorVec4(ImGuiCol_MenuBarBg));
  ImGui::Begin("##status", nullptr, kFixedWindow | ImGuiWindowFlags_NoScrollbar);
  const std::string& shaderError = r.shaders.lastError();
  if (!shaderError.empty()) {
    ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "shader: %s", shaderError.substr(0, shaderError.find('\n')).c_str());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", shaderError.c_str());
  } else if (s.messageIsError) {
    ImGui::TextColored(ImVec4(1, 0.55f, 0.4f, 1), "%s", s.message.c_str());
  } else {
    ImGui::TextUnformatted(s.message.c_str());
  }
  char pupil[48] = "";
  if (r.a.sceneHasEyes())  // eyes in view: the adapting pupil's diameter
    std::snprintf(pupil, sizeof pupil, "pupil %.2f mm   ", r.a.pupilDiameterMm());
  char right[320];
  std::snprintf(right, sizeof right, "%s%dx%d   render %.1f ms   frame %.1f ms   %s", pupil, r.width, r.height,
                r.renderMs, info.frameMs, info.glRenderer.c_str());
  const float w = ImGui::CalcTextSize(right).x;
  ImGui::SameLine(std::max(ImGui::GetCursorPosX() + 20.0f, size.x - w - 10.0f));
  ImGui::TextDisabled("%s", right);
  ImGui::End();
  ImGui::PopStyleColor();
  ImGui::PopStyleVar();
}

void handleBrowserResult(EditorState& s) {
  std::string picked;
  if (!drawFileBrowser(s.browser, picked)) return;
  s.settings.lastDir = fs::path(picked).parent_path().string();
  switch (s.browser.purpose) {
    case BrowseFor::OpenPreset: openFile(s, picked); break;
    case BrowseFor::PartTexture: setPartTexture(s, s.browser.part, s.browser.slot, picked); break;
    case BrowseFor::SavePresetAs: savePreset(s, picked); break;
    case BrowseFor::LoadB: loadB(s, picked); break;
    case BrowseFor::ScreenshotAs: requestScreenshot(s, picked); break;
    case BrowseFor::ParamPath: {
      if (s.browser.param < 0 || s.browser.param >= kParamCount) break;
      ParamValue v = s.doc.look()[P(s.browser.param)];
      v.path = picked;
      s.doc.applyEdit(P(s.browser.param), v);
      break;
    }
  }
}

void modals(EditorState& s) {
  const ImVec2 center(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetIO().DisplaySize.y * 0.5f);
  if (s.confirmRequested) {
    ImGui::OpenPopup("Unsaved changes");
    s.confirmRequested = false;
  }
  ImGui::SetNextWindowPos(center, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    const std::string name = s.doc.path().empty() ? "The untitled look" : fs::path(s.doc.path()).filename().string();
    ImGui::Text("%s has unsaved changes.", name.c_str());
    ImGui::TextUnformatted("Save them before continuing?");
    ImGui::Spacing();
    if (ImGui::Button("Save", ImVec2(90, 0))) answerPrompt(s, PromptAnswer::Save);
    ImGui::SameLine();
    if (ImGui::Button("Discard", ImVec2(90, 0))) answerPrompt(s, PromptAnswer::Discard);
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(90, 0)) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape)))
      answerPrompt(s, PromptAnswer::Cancel);
    // Closes however it was answered (buttons, a script); Save As may still be open.
    if (!promptPending(s) || s.browser.requestOpen) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
  if (!s.errorText.empty() && !ImGui::IsPopupOpen("###error")) ImGui::OpenPopup((s.errorTitle + "###error").c_str());
  ImGui::SetNextWindowPos(center, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSizeConstraints(ImVec2(420, 0), ImVec2(900, 600));
  if (ImGui::BeginPopupModal((s.errorTitle + "###error").c_str(), nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextColored(ImVec4(1, 0.55f, 0.45f, 1), "Nothing was changed. Problems:");
    ImGui::Separator();
    ImGui::TextUnformatted(s.errorText.c_str());
    ImGui::Separator();
    if (ImGui::Button("OK", ImVec2(90, 0)) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter)) ||
        ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
      s.errorText.clear();
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Copy")) ImGui::SetClipboardText(s.errorText.c_str());
    ImGui::EndPopup();
  }
  handleBrowserResult(s);
}

void curveSandbox(EditorState& s) {
  if (!s.showCurveSandbox) return;
  ImGui::SetNextWindowSize(ImVec2(360, 300), ImGuiCond_FirstUseEver);
  if (ImGui::Begin("Curve editor sandbox", &s.showCurveSandbox)) {
    ImGui::TextDisabled("The widget Curve parameters use (not part of the look)");
    static CurveWidgetState st;
    curveWidget("sandbox", s.sandboxCurve, st, ImVec2(0, 200));
  }
  ImGui::End();
}

}  // namespace

std::string windowTitle(const EditorState& s) {
  const std::string name = s.doc.path().empty() ? "untitled" : s.doc.path();
  return name + (s.doc.dirty() ? "*" : "") + " - eyetooth";
}

void handleShortcuts(EditorState& s) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput || modalOpen()) return;  // text fields keep their own Ctrl+Z
  auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
  const bool ctrl = io.KeyCtrl, shift = io.KeyShift;
  if (ctrl && pressed(GLFW_KEY_Z)) {
    if (shift) s.doc.redo();
    else s.doc.undo();
  } else if (ctrl && pressed(GLFW_KEY_Y)) {
    s.doc.redo();
  } else if (ctrl && pressed(GLFW_KEY_S)) {
    cancelPending(s);
    if (shift) saveAs(s);
    else savePreset(s);
  } else if (ctrl && pressed(GLFW_KEY_O)) {
    browseOpen(s);
  } else if (ctrl && pressed(GLFW_KEY_N)) {
    requestNew(s);
  } else if (ctrl && pressed(GLFW_KEY_Q)) {
    requestQuit(s);
  } else if (ctrl && pressed(GLFW_KEY_B)) {
    snapshotB(s);
  } else if (pressed(GLFW_KEY_F12)) {
    requestScreenshot(s);
  } else if (!ctrl && pressed(GLFW_KEY_1)) {
    s.compare.mode = ViewMode::A;
  } else if (!ctrl && pressed(GLFW_KEY_2) && s.compare.hasB) {
    s.compare.mode = ViewMode::Split;
  } else if (!ctrl && pressed(GLFW_KEY_3) && s.compare.hasB) {
    s.compare.mode = ViewMode::Difference;
  }
}

void drawEditorUi(EditorState& s, ViewportRenderers& r, const FrameInfo& info) {
  menuBar(s);
  const ImGuiIO& io = ImGui::GetIO();
  const float top = ImGui::GetFrameHeight();  // the main menu bar
  const float statusH = ImGui::GetTextLineHeight() + 8.0f;
  const float bodyH = std::max(1.0f, io.DisplaySize.y - top - statusH);
  s.settings.panelWidth = std::clamp(s.settings.panelWidth, 260.0f, std::max(260.0f, io.DisplaySize.x - 200.0f));
  const float panelW = s.settings.panelWidth;
  const float viewW = std::max(1.0f, io.DisplaySize.x - panelW - kSplitterWidth);

  ImGui::SetNextWindowPos(ImVec2(0, top));
  ImGui::SetNextWindowSize(ImVec2(viewW, bodyH));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(6, 6));
  ImGui::Begin("##viewport", nullptr, kFixedWindow | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse | kClearedBackground);
  drawViewport(s, r);
  ImGui::End();
  ImGui::PopStyleVar();

  ImGui::SetNextWindowPos(ImVec2(viewW, top));
  ImGui::SetNextWindowSize(ImVec2(kSplitterWidth, bodyH));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(1, 1));  // default 32 px would cover the panel
  ImGui::Begin("##splitter", nullptr, kFixedWindow | ImGuiWindowFlags_NoScrollbar | kClearedBackground);
  ImGui::InvisibleButton("split", ImVec2(kSplitterWidth, bodyH));
  if (ImGui::IsItemHovered() || ImGui::IsItemActive()) ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
  if (ImGui::IsItemActive()) s.settings.panelWidth -= io.MouseDelta.x;
  ImGui::End();
  ImGui::PopStyleVar(3);

  ImGui::SetNextWindowPos(ImVec2(viewW + kSplitterWidth, top));
  ImGui::SetNextWindowSize(ImVec2(panelW, bodyH));
  ImGui::Begin("##panel", nullptr, kFixedWindow | kClearedBackground);
  if (ImGui::BeginTabBar("panel-tabs")) {
    if (ImGui::BeginTabItem("Look")) {
      drawParamPanel(s);
      ImGui::EndTabItem();
    }
    const ImGuiTabItemFlags sceneFlags = s.scene.revealSelected ? ImGuiTabItemFlags_SetSelected : 0;
    if (ImGui::BeginTabItem("Scene", nullptr, sceneFlags)) {
      drawScenePanel(s);
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Presets")) {
      presetsTab(s);
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("History")) {
      historyTab(s);
      ImGui::EndTabItem();
    }
    ImGui::EndTabBar();
  }
  ImGui::End();

  statusBar(s, r, info, ImVec2(0, io.DisplaySize.y - statusH), ImVec2(io.DisplaySize.x, statusH));
  drawExportDialog(s);
  curveSandbox(s);
  modals(s);
}

}  // namespace eyetooth::editor
