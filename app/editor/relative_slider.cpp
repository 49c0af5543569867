#include "app/editor/relative_slider.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace eyetooth::editor {

namespace {

void sliderFill(float fraction) {
  if (!ImGui::IsItemVisible()) return;  // scrolled out of the panel (a draw list draws regardless)
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  ImGui::GetWindowDrawList()->AddRectFilled(a, ImVec2(a.x + fraction * (b.x - a.x), b.y),
                                            ImGui::GetColorU32(ImGuiCol_SliderGrab, 0.35f),
                                            ImGui::GetStyle().FrameRounding);
}

}  // namespace

float sliderFraction(float v, float lo, float hi, bool log) {
  if (!(hi > lo) || !std::isfinite(v)) return 0.0f;
  if (!log) return std::clamp((v - lo) / (hi - lo), 0.0f, 1.0f);
  const float eps = lo > 0.0f ? lo : hi * 1e-3f;  // ImGui's log drag treats 0 with an epsilon too
  return std::clamp(std::log(std::max(v, eps) / eps) / std::log(hi / eps), 0.0f, 1.0f);
}

bool relativeSlider(const char* id, float* v, float lo, float hi, const char* format, bool log, bool clamp) {
  // ImGui's drag speed is value units per pixel; on a log scale it is taken per (hi - lo) of
  // the normalised range, so the same speed sweeps the whole range over the widget's width.
  const float speed = (hi - lo) / std::max(ImGui::CalcItemWidth(), 1.0f);
  const ImGuiSliderFlags flags = (clamp ? ImGuiSliderFlags_AlwaysClamp : 0) | (log ? ImGuiSliderFlags_Logarithmic : 0);
  const bool changed = ImGui::DragFloat(id, v, speed, lo, hi, format, flags);
  sliderFill(sliderFraction(*v, lo, hi, log));
  return changed;
}

bool relativeSliderInt(const char* id, int* v, int lo, int hi) {
  const float speed = float(hi - lo) / std::max(ImGui::CalcItemWidth(), 1.0f);
  const bool changed = ImGui::DragInt(id, v, std::max(speed, 0.02f), lo, hi, "%d", ImGuiSliderFlags_AlwaysClamp);
  sliderFill(sliderFraction(float(*v), float(lo), float(hi), false));
  return changed;
}

}  // namespace eyetooth::editor
