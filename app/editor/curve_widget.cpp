#include "app/editor/curve_widget.h"

#include <algorithm>
#include <cstdio>

#include "app/editor/curve_edit.h"

namespace eyetooth::editor {

namespace {
constexpr float kPointRadius = 5.0f;   // pixels
constexpr float kHitRadius = 8.0f;     // pixels
constexpr int kPlotSamples = 128;

void trackItem(CurveWidgetResult& r) {
  if (ImGui::IsItemActivated()) r.activated = true;
  if (ImGui::IsItemDeactivated()) r.deactivated = true;
}
}  // namespace

CurveWidgetResult curveWidget(const char* id, Curve& curve, CurveWidgetState& st, ImVec2 size) {
  CurveWidgetResult r;
  ImGui::PushID(id);
  if (size.x <= 0) size.x = ImGui::GetContentRegionAvail().x;
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  const ImVec2 p1(p0.x + size.x, p0.y + size.y);
  ImGui::InvisibleButton("canvas", size, ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
  const bool hovered = ImGui::IsItemHovered();
  const bool active = ImGui::IsItemActive();
  trackItem(r);

  // [0,1]^2 maps to the canvas inset by a point's radius, so end points are whole.
  const float pad = kPointRadius + 2.0f;
  const ImVec2 q0(p0.x + pad, p0.y + pad), q1(p1.x - pad, p1.y - pad);
  const glm::vec2 span(std::max(q1.x - q0.x, 1.0f), std::max(q1.y - q0.y, 1.0f));
  auto toScreen = [&](glm::vec2 q) { return ImVec2(q0.x + q.x * span.x, q1.y - q.y * span.y); };
  auto toCurve = [&](ImVec2 s) { return glm::vec2((s.x - q0.x) / span.x, (q1.y - s.y) / span.y); };
  const glm::vec2 mouse = toCurve(ImGui::GetIO().MousePos);
  const int hit = hovered || active ? curveHit(curve, mouse, span, kHitRadius) : -1;

  if (hovered && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left) && hit < 0) {
    const int i = curveInsert(curve, mouse);
    if (i >= 0) {
      st.selected = i;
      r.changed = true;
    }
  } else if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    st.selected = hit;
    st.dragging = hit;
  }
  if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Right) && hit >= 0) {
    if (curveDelete(curve, hit)) {
      st.selected = -1;
      r.changed = true;
    }
  }
  if (active && st.dragging >= 0 && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f)) {
    const glm::vec2 before = curve[st.dragging];
    curveMove(curve, st.dragging, mouse);
    r.changed = r.changed || curve[st.dragging] != before;
  }
  if (!active) st.dragging = -1;
  if ((hovered || ImGui::IsItemFocused()) && st.selected >= 0 &&
      ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Delete))) {
    if (curveDelete(curve, st.selected)) {
      st.selected = -1;
      r.changed = true;
    }
  }
  if (st.selected >= int(curve.size())) st.selected = -1;

  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(p0, p1, IM_COL32(24, 25, 28, 255), 3.0f);
  for (int k = 0; k <= 4; ++k) {
    const float t = k / 4.0f;
    const ImU32 col = IM_COL32(255, 255, 255, k == 0 || k == 4 ? 45 : 22);
    dl->AddLine(toScreen({t, 0.0f}), toScreen({t, 1.0f}), col);
    dl->AddLine(toScreen({0.0f, t}), toScreen({1.0f, t}), col);
  }
  dl->AddRect(p0, p1, IM_COL32(255, 255, 255, 60), 3.0f);
  ImVec2 pts[kPlotSamples];
  float ys[kPlotSamples];
  sampleCurve(curve, kPlotSamples, ys);
  for (int k = 0; k < kPlotSamples; ++k)
    pts[k] = toScreen(glm::vec2(k / float(kPlotSamples - 1), std::clamp(ys[k], 0.0f, 1.0f)));
  dl->PushClipRect(p0, p1, true);
  dl->AddPolyline(pts, kPlotSamples, IM_COL32(230, 180, 90, 255), 0, 2.0f);
  for (int i = 0; i < int(curve.size()); ++i) {
    const ImVec2 s = toScreen(curve[i]);
    const bool sel = i == st.selected, hot = i == hit;
    dl->AddCircleFilled(s, kPointRadius, sel ? IM_COL32(255, 255, 255, 255) : IM_COL32(230, 180, 90, 255));
    if (hot || sel) dl->AddCircle(s, kPointRadius + 2.5f, IM_COL32(255, 255, 255, 200), 0, 1.5f);
  }
  dl->PopClipRect();
  if (hovered && !active)
    ImGui::SetTooltip("%.3f, %.3f\nDouble-click: add point\nDrag: move\nRight-click / Delete: remove", mouse.x,
                      mouse.y);

  // Numeric entry for the selected point.
  if (st.selected >= 0) {
    float xy[2] = {curve[st.selected].x, curve[st.selected].y};
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.6f);
    if (ImGui::DragFloat2("point", xy, 0.002f, 0.0f, 1.0f, "%.3f")) {
      curveMove(curve, st.selected, glm::vec2(xy[0], xy[1]));
      r.changed = true;
    }
    trackItem(r);
    ImGui::SameLine();
    ImGui::BeginDisabled(int(curve.size()) <= kCurveMinPoints);
    if (ImGui::SmallButton("Delete")) {
      if (curveDelete(curve, st.selected)) {
        st.selected = -1;
        r.changed = true;
      }
    }
    ImGui::EndDisabled();
  } else {
    ImGui::TextDisabled("%d points; double-click to add", int(curve.size()));
  }
  ImGui::PopID();
  return r;
}

}  // namespace eyetooth::editor
