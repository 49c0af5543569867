#include "app/editor/param_panel.h"
#include "app/editor/relative_slider.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "app/editor/curve_edit.h"
#include "app/editor/editor_actions.h"
#include "app/editor/scene_actions.h"
#include "render/core/camera.h"
#include "render/core/environment.h"

namespace eyetooth::editor {

namespace {

const ImVec4 kModifiedColor(0.95f, 0.75f, 0.35f, 1.0f);
const std::vector<std::string> kImageExts = {".exr", ".hdr", ".png", ".jpg", ".jpeg"};

// Undo bookkeeping for the widget just drawn: a press starts a gesture, the
// release ends it (Document commits one step only if the look changed, which
// is what IsItemDeactivatedAfterEdit reports).
void trackGesture(Document& doc) {
  if (ImGui::IsItemActivated()) doc.beginGesture();
  if (ImGui::IsItemDeactivatedAfterEdit() || ImGui::IsItemDeactivated()) doc.endGesture();
}

// An edit while any item is held (the first frame of a drag, a colour picker
// popup) belongs to that gesture; the editor ends it when nothing is active.
void edit(Document& doc, P id, const ParamValue& v) {
  if (ImGui::IsAnyItemActive()) doc.beginGesture();
  doc.applyEdit(id, v);
}

std::string floatFormat(const ParamDesc& d) {
  // Short units go into the slider text; long ones only into the tooltip.
  std::string unit = d.unit.size() <= 12 ? d.unit : "";
  for (size_t p = 0; (p = unit.find('%', p)) != std::string::npos; p += 2) unit.insert(p, "%");
  return unit.empty() ? "%.3f" : "%.3f " + unit;
}

void tooltip(const ParamDesc& d, const Look& look, P id) {
  if (!ImGui::IsItemHovered()) return;
  ImGui::BeginTooltip();
  ImGui::PushTextWrapPos(ImGui::GetFontSize() * 28.0f);
  ImGui::TextUnformatted(d.name.c_str());
  ImGui::Separator();
  ImGui::TextUnformatted(d.help.c_str());
  if (!d.unit.empty()) ImGui::TextDisabled("unit: %s", d.unit.c_str());
  if (d.type == ParamType::Float || d.type == ParamType::Int || d.type == ParamType::Vec3)
    ImGui::TextDisabled("range: %g .. %g", d.min, d.max);
  ImGui::TextDisabled("default: %s", formatParamValue(id, d.def).c_str());
  if (!look.isDefault(id)) ImGui::TextDisabled("current: %s", formatParamValue(id, look[id]).c_str());
  ImGui::PopTextWrapPos();
  ImGui::EndTooltip();
}

// A small circular-arrow button; active only when the value is not the default.
bool resetButton(const char* id, bool enabled) {
  const float sz = ImGui::GetFrameHeight();
  const ImVec2 p = ImGui::GetCursorScreenPos();
  ImGui::BeginDisabled(!enabled);
  const bool pressed = ImGui::InvisibleButton(id, ImVec2(sz, sz));
  const bool hovered = ImGui::IsItemHovered();
  ImGui::EndDisabled();
  // Scrolled out of the panel: nothing to draw (ImGui's own widgets skip themselves there, a
  // draw list does not; every row's arc was ~2/3 of the panel's vertices, and the UI is bound
  // by its triangles on llvmpipe).
  if (!ImGui::IsItemVisible()) return pressed;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImU32 col = !enabled ? IM_COL32(255, 255, 255, 40) : hovered ? IM_COL32(255, 255, 255, 255)
                                                                     : IM_COL32(240, 190, 90, 230);
  const ImVec2 c(p.x + sz * 0.5f, p.y + sz * 0.5f);
  const float r = sz * 0.27f;
  dl->PathArcTo(c, r, 0.6f, 5.6f, 16);
  dl->PathStroke(col, 0, 1.6f);
  const ImVec2 tip(c.x + r * std::cos(0.6f), c.y + r * std::sin(0.6f));
  dl->AddTriangleFilled(ImVec2(tip.x - 3.5f, tip.y - 1.0f), ImVec2(tip.x + 3.0f, tip.y - 1.5f),
                        ImVec2(tip.x, tip.y + 3.5f), col);
  if (hovered && enabled) ImGui::SetTooltip("Reset to default");
  return pressed;
}

// One parameter's widget; edits go through Document so undo sees them.
void paramWidget(EditorState& s, P id) {
  Document& doc = s.doc;
  const ParamDesc& d = paramDesc(id);
  ParamValue v = doc.look()[id];
  bool changed = false;
  ImGui::SetNextItemWidth(-1.0f);
  switch (d.type) {
    case ParamType::Float: {
      // Wide ranges (exponents, intensities) are easier on a log scale.
      const bool logScale = d.min >= 0.0f && d.max - d.min >= 1000.0f;
      changed = relativeSlider("##v", &v.v.x, d.min, d.max, floatFormat(d).c_str(), logScale);
      break;
    }
    case ParamType::Int:
      changed = relativeSliderInt("##v", &v.i, int(d.min), int(d.max));
      break;
    case ParamType::Bool: {
      bool b = v.i != 0;
      changed = ImGui::Checkbox("##v", &b);
      v.i = b ? 1 : 0;
      break;
    }
    case ParamType::Enum: {
      const char* preview = v.i >= 0 && v.i < int(d.options.size()) ? d.options[v.i].c_str() : "?";
      if (ImGui::BeginCombo("##v", preview)) {
        for (int k = 0; k < int(d.options.size()); ++k) {
          if (ImGui::Selectable(d.options[k].c_str(), k == v.i)) {
            changed = k != v.i;
            v.i = k;
          }
          if (k == v.i) ImGui::SetItemDefaultFocus();
        }
        ImGui::EndCombo();
      }
      break;
    }
    case ParamType::Color: {
      ImGuiColorEditFlags flags = ImGuiColorEditFlags_Float | ImGuiColorEditFlags_InputRGB;
      if (d.max > 1.0f) flags |= ImGuiColorEditFlags_HDR;
      changed = ImGui::ColorEdit3("##v", &v.v.x, flags);
      if (changed) v.v = glm::clamp(v.v, glm::vec3(0.0f), glm::vec3(d.max > 0 ? d.max : 1.0f));
      break;
    }
    case ParamType::Vec3: {
      const float speed = std::clamp((d.max - d.min) * 1e-6f, 0.001f, 0.05f);
      changed = ImGui::DragFloat3("##v", &v.v.x, speed, d.min, d.max, "%.3f", ImGuiSliderFlags_AlwaysClamp);
      break;
    }
    case ParamType::Curve: {
      CurveWidgetResult r = curveWidget("##curve", v.curve, s.curves[int(id)], ImVec2(0, 150));
      if (r.activated) doc.beginGesture();
      if (r.changed) edit(doc, id, v);
      if (r.deactivated) doc.endGesture();
      return;
    }
    case ParamType::Path: {
      ImGui::SetNextItemWidth(-ImGui::GetFrameHeight() * 2.0f);
      changed = ImGui::InputText("##v", &v.path, ImGuiInputTextFlags_EnterReturnsTrue);
      if (ImGui::IsItemHovered()) s.hoveredPathParam = int(id);
      ImGui::SameLine(0, 4);
      if (ImGui::Button("...")) {
        openFileBrowser(s.browser, BrowseFor::ParamPath, "Choose " + d.name, s.settings.lastDir,
                        id == P::scene_mesh ? meshExtensions() : id == P::env_path ? environmentExtensions() : kImageExts,
                        v.path);
        s.browser.param = int(id);
      }
      if (ImGui::IsItemHovered()) s.hoveredPathParam = int(id);
      break;
    }
  }
  if (changed) edit(doc, id, v);
  trackGesture(doc);
  tooltip(d, doc.look(), id);
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  s.widgetRects[int(id)] = glm::vec4(a.x, a.y, b.x, b.y);
  if (s.revealParam == int(id)) {
    ImGui::SetScrollHereY(0.5f);
    s.revealParam = -1;
  }
}

// Hand-written: the table has the FOV; look developers think in millimetres.
void focalLengthRow(Document& doc) {
  ImGui::TableNextRow();
  ImGui::TableSetColumnIndex(0);
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted("focal length");
  ImGui::TableSetColumnIndex(1);
  float mm = focalLengthFromFov(doc.look().f(P::camera_fov));
  const ParamDesc& fov = paramDesc(P::camera_fov);
  const float minMm = focalLengthFromFov(fov.max), maxMm = focalLengthFromFov(fov.min);
  ImGui::SetNextItemWidth(-1.0f);
  if (relativeSlider("##focal", &mm, minMm, maxMm, "%.1f mm", true)) {
    ParamValue v = doc.look()[P::camera_fov];
    v.v.x = std::clamp(fovFromFocalLength(mm), fov.min, fov.max);
    edit(doc, P::camera_fov, v);
  }
  trackGesture(doc);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Focal length on a 24 mm-high sensor (sets camera.fov)");
}

bool matches(const ImGuiTextFilter& f, const ParamDesc& d) {
  return f.PassFilter(d.name.c_str()) || f.PassFilter(d.help.c_str());
}

}  // namespace

std::string groupTitle(const std::string& g) {
  std::string t = g;
  if (!t.empty()) t[0] = char(std::toupper(static_cast<unsigned char>(t[0])));
  size_t k = t.size();
  while (k > 0 && std::isdigit(static_cast<unsigned char>(t[k - 1]))) --k;
  if (k > 0 && k < t.size()) t.insert(k, " ");
  return t;
}

std::string fieldTitle(const std::string& f) {
  std::string t = f;
  std::replace(t.begin(), t.end(), '_', ' ');
  return t;
}

void drawParamPanel(EditorState& s) {
  if (s.paramFilter.size() > 255) s.paramFilter.resize(255);  // ImGuiTextFilter's buffer
  s.hoveredPathParam = -1;  // set again below by the Path widget under the mouse
  ImGui::SetNextItemWidth(-1.0f);
  ImGui::InputText("##filter", &s.paramFilter);
  const ImGuiTextFilter filter(s.paramFilter.c_str());
  if (!filter.IsActive() && !ImGui::IsItemActive()) {
    const ImVec2 r = ImGui::GetItemRectMin();
    ImGui::GetWindowDrawList()->AddText(ImVec2(r.x + ImGui::GetStyle().FramePadding.x, r.y +
                                               ImGui::GetStyle().FramePadding.y),
                                        ImGui::GetColorU32(ImGuiCol_TextDisabled), "Filter parameters");
  }
  ImGui::Spacing();

  const auto& table = paramTable();
  Document& doc = s.doc;
  ImGui::BeginChild("params");
  for (const std::string& group : paramGroups()) {
    std::vector<P> ids;
    bool groupDefault = true;
    for (int i = 0; i < int(table.size()); ++i) {
      if (table[i].group != group) continue;
      groupDefault = groupDefault && doc.look().isDefault(P(i));
      if (matches(filter, table[i])) ids.push_back(P(i));
    }
    if (ids.empty()) continue;
    ImGui::PushID(group.c_str());
    const std::string title = groupTitle(group) + "###header";
    const bool open = ImGui::CollapsingHeader(title.c_str(), ImGuiTreeNodeFlags_DefaultOpen |
                                                                ImGuiTreeNodeFlags_AllowItemOverlap);
    if (ImGui::BeginPopupContextItem("group-menu")) {
      if (ImGui::MenuItem("Reset group to defaults", nullptr, false, !groupDefault)) doc.resetGroup(group);
      ImGui::EndPopup();
    }
    ImGui::SameLine(ImGui::GetWindowContentRegionMax().x - ImGui::GetFrameHeight());
    if (resetButton("reset-group", !groupDefault)) doc.resetGroup(group);
    if (open && ImGui::BeginTable("rows", 3, ImGuiTableFlags_SizingStretchProp)) {
      ImGui::TableSetupColumn("name", ImGuiTableColumnFlags_WidthStretch, 0.42f);
      ImGui::TableSetupColumn("value", ImGuiTableColumnFlags_WidthStretch, 0.58f);
      ImGui::TableSetupColumn("reset", ImGuiTableColumnFlags_WidthFixed, ImGui::GetFrameHeight());
      for (P id : ids) {
        const ParamDesc& d = paramDesc(id);
        ImGui::PushID(int(id));
        ImGui::TableNextRow();
        ImGui::TableSetColumnIndex(0);
        ImGui::AlignTextToFramePadding();
        const bool isDefault = doc.look().isDefault(id);
        if (!isDefault) ImGui::PushStyleColor(ImGuiCol_Text, kModifiedColor);
        ImGui::TextUnformatted(fieldTitle(d.field).c_str());
        if (!isDefault) ImGui::PopStyleColor();
        tooltip(d, doc.look(), id);
        ImGui::TableSetColumnIndex(1);
        paramWidget(s, id);
        ImGui::TableSetColumnIndex(2);
        if (resetButton("reset", !isDefault)) doc.resetParam(id);
        ImGui::PopID();
      }
      if (group == "camera" && matches(filter, paramDesc(P::camera_fov))) focalLengthRow(doc);
      ImGui::EndTable();
    }
    ImGui::PopID();
  }
  ImGui::EndChild();
}

}  // namespace eyetooth::editor
