#include "app/editor/viewport.h"

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "app/editor/camera_controls.h"
#include "app/editor/editor_actions.h"
#include "render/core/image.h"
#include "render/gl/shader_program.h"

namespace eyetooth::editor {

namespace {

bool comparing(const EditorState& s) { return s.compare.hasB && s.compare.mode != ViewMode::A; }

ImTextureID texId(const Texture2D& t) { return reinterpret_cast<ImTextureID>(static_cast<intptr_t>(t.id())); }

void toolbar(EditorState& s) {
  CompareState& c = s.compare;
  auto modeButton = [&](const char* label, ViewMode m, bool enabled) {
    ImGui::BeginDisabled(!enabled);
    if (ImGui::RadioButton(label, c.mode == m)) c.mode = m;
    ImGui::EndDisabled();
    ImGui::SameLine();
  };
  modeButton("A", ViewMode::A, true);
  modeButton("A | B", ViewMode::Split, c.hasB);
  modeButton("A - B", ViewMode::Difference, c.hasB);
  ImGui::TextDisabled("|");
  ImGui::SameLine();
  if (ImGui::Button("Snapshot B")) snapshotB(s);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("B = the current look, to compare edits against");
  ImGui::SameLine();
  if (ImGui::Button("Load B...")) {
    openFileBrowser(s.browser, BrowseFor::LoadB, "Load B from preset",
                    s.sourceDir.empty() ? "." : s.sourceDir + "/presets", {".json"});
  }
  if (c.hasB) {
    ImGui::SameLine();
    ImGui::TextDisabled("B: %s", c.bLabel.c_str());
  }
  if (c.mode == ViewMode::Difference && c.hasB) {
    ImGui::SameLine();
    ImGui::SetNextItemWidth(120.0f);
    ImGui::SliderFloat("gain", &c.diffGain, 1.0f, 64.0f, "x%.0f", ImGuiSliderFlags_Logarithmic);
  }
}

void navigate(EditorState& s, float viewportHeight) {
  const ImGuiIO& io = ImGui::GetIO();
  if (ImGui::IsItemActivated()) s.doc.beginGesture();
  if (ImGui::IsItemActive() && (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f)) {
    Look l = s.doc.look();
    const bool pan = io.MouseDown[ImGuiMouseButton_Middle] || (io.MouseDown[ImGuiMouseButton_Left] && io.KeyShift);
    const bool zoom = io.MouseDown[ImGuiMouseButton_Right] || (io.MouseDown[ImGuiMouseButton_Left] && io.KeyCtrl);
    if (pan) panCamera(l, io.MouseDelta.x, io.MouseDelta.y, viewportHeight);
    else if (zoom) zoomCamera(l, -io.MouseDelta.y * 0.05f);
    else if (io.MouseDown[ImGuiMouseButton_Left]) orbitCamera(l, io.MouseDelta.x, io.MouseDelta.y);
    s.doc.applyLook(l);
  }
  if (ImGui::IsItemDeactivated()) s.doc.endGesture();
  if (ImGui::IsItemHovered() && io.MouseWheel != 0.0f && !ImGui::IsItemActive()) {
    // Notches in quick succession are one undo step.
    s.doc.beginGesture();
    s.wheelGestureEnd = ImGui::GetTime() + 0.4;
    Look l = s.doc.look();
    zoomCamera(l, io.MouseWheel);
    s.doc.applyLook(l);
  }
}

void overlayText(ImDrawList* dl, ImVec2 p, ImU32 col, const char* text) {
  const ImVec2 sz = ImGui::CalcTextSize(text);
  dl->AddRectFilled(ImVec2(p.x - 4, p.y - 2), ImVec2(p.x + sz.x + 4, p.y + sz.y + 2), IM_COL32(0, 0, 0, 150), 3.0f);
  dl->AddText(p, col, text);
}

void writeScreenshot(EditorState& s, ViewportRenderers& r) {
  const std::string path = s.screenshotPath;
  s.screenshotPath.clear();
  try {
    const Image img = comparing(s) ? r.compare.read() : r.a.readDisplay();
    writeImage(path, img);
    showMessage(s, "screenshot " + path + " (" + std::to_string(img.width) + "x" + std::to_string(img.height) + ")");
  } catch (const std::exception& e) {
    showMessage(s, std::string("screenshot failed: ") + e.what(), true);
  }
}

}  // namespace

const Texture2D& renderViewport(EditorState& s, ViewportRenderers& r, int w, int h) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  bool rendered = false;
  // While a turntable export runs it owns the GL time (one frame per UI frame): the
  // viewport keeps showing its last image.
  if (s.exportJob.running && r.validA) return comparing(s) ? r.compare.output() : r.a.displayTexture();
  // The pupil adapts in real time (spec 1.5): advance it by the wall time since the last
  // frame (the first frame settles it) and re-render while it still moves.
  const double now = std::chrono::duration<double>(t0.time_since_epoch()).count();
  const double dt = r.lastPupilUpdate < 0.0 ? -1.0 : std::min(now - r.lastPupilUpdate, 0.25);
  r.lastPupilUpdate = now;
  const double pupilBefore = r.a.pupilDiameterMm();
  r.a.updatePupil(s.doc.look(), dt);
  const bool pupilMoving = std::abs(r.a.pupilDiameterMm() - pupilBefore) > 1e-3;
  if (!r.validA || r.aw != w || r.ah != h || r.lastA != s.doc.look() || pupilMoving) {
    r.validA = false;
    r.a.render(s.doc.look(), w, h);
    r.lastA = s.doc.look();
    r.aw = w;
    r.ah = h;
    r.validA = rendered = true;
  }
  if (!comparing(s)) {
    if (rendered) {
      glFinish();
      r.renderMs = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    }
    return r.a.displayTexture();
  }
  if (!r.validB || r.bw != w || r.bh != h || r.lastB != s.compare.b) {
    r.validB = false;
    r.b.updatePupil(s.compare.b, -1.0);
    r.b.render(s.compare.b, w, h);
    r.lastB = s.compare.b;
    r.bw = w;
    r.bh = h;
    r.validB = rendered = true;
  }
  const CompareMode mode = s.compare.mode == ViewMode::Difference ? CompareMode::Difference : CompareMode::Split;
  r.compare.run(r.shaders, r.a.displayTexture(), r.b.displayTexture(), mode, s.compare.split, s.compare.diffGain);
  if (rendered) {
    glFinish();
    r.renderMs = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  }
  return r.compare.output();
}

void drawViewport(EditorState& s, ViewportRenderers& r) {
  toolbar(s);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
  // While a drag edits the look, half resolution keeps software GL interactive;
  // at rest (and for screenshots) the viewport has its full pixel size.
  const float res = s.doc.inGesture() && s.screenshotPath.empty() ? 0.5f : 1.0f;
  const int w = std::clamp(int(avail.x * scale.x * res), 1, kMaxImageDim);
  const int h = std::clamp(int(avail.y * scale.y * res), 1, kMaxImageDim);
  const ImVec2 size(std::max(avail.x, 1.0f), std::max(avail.y, 1.0f));
  r.width = w;
  r.height = h;
  ImDrawList* dl = ImGui::GetWindowDrawList();

  const Texture2D* tex = nullptr;
  try {
    tex = &renderViewport(s, r, w, h);
    r.renderError.clear();
  } catch (const std::exception& e) {
    r.renderError = e.what();
  }
  if (tex) dl->AddImage(texId(*tex), origin, ImVec2(origin.x + size.x, origin.y + size.y), ImVec2(0, 1), ImVec2(1, 0));
  else dl->AddRectFilled(origin, ImVec2(origin.x + size.x, origin.y + size.y), IM_COL32(40, 10, 10, 255));

  // The divider is submitted before the navigation area so it wins the hover.
  if (comparing(s) && s.compare.mode == ViewMode::Split) {
    const float x = origin.x + s.compare.split * size.x;
    ImGui::SetCursorScreenPos(ImVec2(x - 5.0f, origin.y));
    ImGui::InvisibleButton("divider", ImVec2(10.0f, size.y));
    if (ImGui::IsItemHovered() || ImGui::IsItemActive()) ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
    if (ImGui::IsItemActive())
      s.compare.split = std::clamp((ImGui::GetIO().MousePos.x - origin.x) / size.x, 0.0f, 1.0f);
    const bool hot = ImGui::IsItemHovered() || ImGui::IsItemActive();
    dl->AddLine(ImVec2(x, origin.y), ImVec2(x, origin.y + size.y), hot ? IM_COL32(255, 210, 120, 255)
                                                                        : IM_COL32(255, 255, 255, 200), 2.0f);
    dl->AddCircleFilled(ImVec2(x, origin.y + size.y * 0.5f), 6.0f, IM_COL32(255, 255, 255, 220));
    overlayText(dl, ImVec2(origin.x + 10, origin.y + 8), IM_COL32(255, 255, 255, 255), "A  current");
    const std::string bText = "B  " + s.compare.bLabel;
    const float bw = ImGui::CalcTextSize(bText.c_str()).x;
    overlayText(dl, ImVec2(origin.x + size.x - bw - 10, origin.y + 8), IM_COL32(255, 255, 255, 255), bText.c_str());
  } else if (comparing(s)) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "|A - B| x%.0f   (B: %s)", s.compare.diffGain, s.compare.bLabel.c_str());
    overlayText(dl, ImVec2(origin.x + 10, origin.y + 8), IM_COL32(255, 255, 255, 255), buf);
  }

  ImGui::SetCursorScreenPos(origin);
  ImGui::InvisibleButton("navigate", size,
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                             ImGuiButtonFlags_MouseButtonMiddle);
  navigate(s, size.y);
  s.viewportRect = glm::vec4(origin.x, origin.y, origin.x + size.x, origin.y + size.y);

  const char* hint = "drag: orbit   shift/middle-drag: pan   wheel, right-drag: zoom";
  const ImVec2 hs = ImGui::CalcTextSize(hint);
  dl->AddText(ImVec2(origin.x + size.x - hs.x - 10, origin.y + size.y - hs.y - 8), IM_COL32(255, 255, 255, 90), hint);
  float y = origin.y + size.y - ImGui::GetTextLineHeight() - 8.0f;
  if (!r.renderError.empty()) {
    overlayText(dl, ImVec2(origin.x + 10, y), IM_COL32(255, 120, 110, 255), r.renderError.c_str());
    y -= ImGui::GetTextLineHeight() + 6.0f;
  }
  if (!r.shaders.lastError().empty()) {
    const std::string& e = r.shaders.lastError();
    const std::string first = "shader error (last good program shown): " + e.substr(0, e.find('\n'));
    overlayText(dl, ImVec2(origin.x + 10, y), IM_COL32(255, 120, 110, 255), first.c_str());
  }
  if (!s.screenshotPath.empty()) {
    if (tex) writeScreenshot(s, r);
    else {
      s.screenshotPath.clear();
      showMessage(s, "screenshot failed: nothing rendered (" + r.renderError + ")", true);
    }
  }
}

}  // namespace eyetooth::editor
