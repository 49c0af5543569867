#include "app/editor/parts_panel.h"
#include "app/editor/relative_slider.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <filesystem>

#include "app/editor/editor_actions.h"
#include "app/editor/scene_actions.h"

namespace fs = std::filesystem;

namespace eyetooth::editor {

namespace {

const ImVec4 kModifiedColor(0.95f, 0.75f, 0.35f, 1.0f);
const ImVec4 kWarningColor(1.0f, 0.7f, 0.35f, 1.0f);
const std::vector<std::string> kImageExts = {".exr", ".hdr", ".png", ".jpg", ".jpeg"};
constexpr int kMaxVisibleRows = 8;   // the parts table scrolls beyond this

const PartOverride* overrideOf(const Look& l, const std::string& part) {
  auto it = l.parts.find(part);
  return it == l.parts.end() ? nullptr : &it->second;
}

// The model combo of one part; the mapped model is marked, choosing it removes the override.
void modelCombo(EditorState& s, const ScenePart& p) {
  const ShadingModel mapped = mappedModel(s.scene, p);
  const PartOverride* o = overrideOf(s.doc.look(), p.name);
  const bool isOverride = o && !o->model.empty();
  if (isOverride) ImGui::PushStyleColor(ImGuiCol_Text, kModifiedColor);
  const bool open = ImGui::BeginCombo("##model", shadingModelInfo(p.model).name);
  if (isOverride) ImGui::PopStyleColor();
  if (ImGui::IsItemHovered() && !open)
    ImGui::SetTooltip("%s\nfrom: %s\nmapped: %s", shadingModelInfo(p.model).help, p.modelSource.c_str(),
                      shadingModelInfo(mapped).name);
  if (!open) return;
  for (const ShadingModelInfo& m : shadingModels()) {
    std::string label = m.name;
    if (m.model == mapped) label += "  (mapped)";
    if (ImGui::Selectable(label.c_str(), m.model == p.model) && m.model != p.model) setPartModel(s, p.name, m.model);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", m.help);
    if (m.model == p.model) ImGui::SetItemDefaultFocus();
  }
  ImGui::EndCombo();
}

void partsTable(EditorState& s) {
  SceneState& sc = s.scene;
  const auto& parts = sc.parts.parts;
  const float rowH = ImGui::GetFrameHeight() + ImGui::GetStyle().CellPadding.y * 2.0f;
  const float h = rowH * float(std::min(int(parts.size()), kMaxVisibleRows) + 1) + ImGui::GetStyle().ScrollbarSize + 4.0f;
  const ImGuiTableFlags flags = ImGuiTableFlags_ScrollX | ImGuiTableFlags_ScrollY | ImGuiTableFlags_RowBg |
                                ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_Resizable |
                                ImGuiTableFlags_SizingFixedFit;
  if (!ImGui::BeginTable("parts", 6, flags, ImVec2(0, h))) return;
  ImGui::TableSetupScrollFreeze(2, 1);
  ImGui::TableSetupColumn("##vis", ImGuiTableColumnFlags_NoResize, ImGui::GetFrameHeight());
  ImGui::TableSetupColumn("part", 0, 120.0f);
  ImGui::TableSetupColumn("model", 0, 120.0f);
  ImGui::TableSetupColumn("triangles", 0, 70.0f);
  ImGui::TableSetupColumn("material", 0, 120.0f);
  ImGui::TableSetupColumn("assigned by", 0, 260.0f);
  ImGui::TableHeadersRow();
  for (size_t i = 0; i < parts.size(); ++i) {
    const ScenePart& p = parts[i];
    ImGui::PushID(int(i));
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    bool visible = p.visible;
    ImGui::BeginDisabled(p.model == ShadingModel::Hidden);
    if (ImGui::Checkbox("##visible", &visible)) setPartVisible(s, p.name, visible);
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
      ImGui::SetTooltip(p.model == ShadingModel::Hidden ? "hidden by its model" : "visible");
    ImGui::TableSetColumnIndex(1);
    const bool selected = sc.selected == p.name;
    if (ImGui::Selectable(p.name.c_str(), selected, ImGuiSelectableFlags_AllowItemOverlap,
                          ImVec2(0, ImGui::GetFrameHeight())))
      selectPart(s, selected ? "" : p.name);
    if (selected && sc.revealSelected) ImGui::SetScrollHereY(0.5f);
    if (ImGui::BeginPopupContextItem("part-menu")) {
      if (ImGui::MenuItem(partIsolated(s, p.name) ? "Show all parts" : "Isolate")) toggleIsolate(s, p.name);
      if (ImGui::MenuItem(p.visible ? "Hide" : "Show")) setPartVisible(s, p.name, !p.visible);
      ImGui::EndPopup();
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s\nclick: select   right-click: isolate, hide", p.name.c_str());
    ImGui::TableSetColumnIndex(2);
    ImGui::SetNextItemWidth(-1.0f);
    modelCombo(s, p);
    ImGui::TableSetColumnIndex(3);
    ImGui::AlignTextToFramePadding();
    ImGui::Text("%zu", p.triangles());
    ImGui::TableSetColumnIndex(4);
    ImGui::TextUnformatted(p.materialName.empty() ? "-" : p.materialName.c_str());
    ImGui::TableSetColumnIndex(5);
    ImGui::TextDisabled("%s", p.modelSource.c_str());
    ImGui::PopID();
  }
  ImGui::EndTable();
}

std::string textureLabel(const TextureRef& t) {
  if (!t.path.empty()) return fs::path(t.path).filename().string();
  return t.image ? "(embedded)" : "";
}

void selectedPart(EditorState& s) {
  SceneState& sc = s.scene;
  const int k = findPart(sc, sc.selected);
  if (k < 0) {
    ImGui::TextDisabled("Click a part in the list, or Alt+click it in the viewport.");
    return;
  }
  const ScenePart& p = sc.parts.parts[size_t(k)];
  const ShadingModelInfo& info = shadingModelInfo(p.model);
  ImGui::Text("%s", p.name.c_str());
  ImGui::SameLine();
  ImGui::TextDisabled("%s%s  %zu triangles", p.materialName.empty() ? "" : "material ",
                      p.materialName.c_str(), p.triangles());
  const bool isolated = partIsolated(s, p.name);
  if (ImGui::Button(isolated ? "Show all parts" : "Isolate")) toggleIsolate(s, p.name);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip(isolated ? "show the parts shown before isolating" : "hide every other part");
  ImGui::SameLine();
  bool visible = p.visible;
  ImGui::BeginDisabled(p.model == ShadingModel::Hidden);
  if (ImGui::Checkbox("visible", &visible)) setPartVisible(s, p.name, visible);
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1.0f);
  modelCombo(s, p);
  ImGui::TextDisabled("assigned by %s", p.modelSource.c_str());
  if (info.slots.empty()) {
    ImGui::TextDisabled("The %s model takes no textures.", info.name);
    return;
  }
  const PartOverride* o = overrideOf(s.doc.look(), p.name);
  if (!ImGui::BeginTable("slots", 3, ImGuiTableFlags_SizingStretchProp)) return;
  ImGui::TableSetupColumn("slot", ImGuiTableColumnFlags_WidthStretch, 0.38f);
  ImGui::TableSetupColumn("file", ImGuiTableColumnFlags_WidthStretch, 0.62f);
  ImGui::TableSetupColumn("buttons", ImGuiTableColumnFlags_WidthFixed, ImGui::GetFrameHeight() * 2.0f + 4.0f);
  for (const TextureSlot& slot : info.slots) {
    ImGui::PushID(slot.name);
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    ImGui::AlignTextToFramePadding();
    std::string path;
    if (o)
      if (auto it = o->textures.find(slot.name); it != o->textures.end()) path = it->second;
    if (!path.empty()) ImGui::PushStyleColor(ImGuiCol_Text, kModifiedColor);
    ImGui::TextUnformatted(slot.name);
    if (!path.empty()) ImGui::PopStyleColor();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", slot.help);
    ImGui::TableSetColumnIndex(1);
    ImGui::SetNextItemWidth(-1.0f);
    std::string fromFile;
    if (auto it = p.textures.find(slot.name); it != p.textures.end() && path.empty()) fromFile = textureLabel(it->second);
    const std::string hint = fromFile.empty() ? "none" : "from the file: " + fromFile;
    if (ImGui::InputTextWithHint("##file", hint.c_str(), &path, ImGuiInputTextFlags_EnterReturnsTrue))
      setPartTexture(s, p.name, slot.name, path);
    const bool hovered = ImGui::IsItemHovered();
    if (hovered && !path.empty()) ImGui::SetTooltip("%s", path.c_str());
    ImGui::TableSetColumnIndex(2);
    if (ImGui::Button("...")) {
      openFileBrowser(s.browser, BrowseFor::PartTexture, "Texture " + p.name + " / " + slot.name,
                      s.settings.lastDir, kImageExts, path);
      s.browser.part = p.name;
      s.browser.slot = slot.name;
    }
    if (hovered || ImGui::IsItemHovered()) {
      s.hoveredSlotPart = p.name;
      s.hoveredSlot = slot.name;
    }
    ImGui::SameLine(0, 4);
    ImGui::BeginDisabled(path.empty());
    if (ImGui::Button("x")) setPartTexture(s, p.name, slot.name, "");
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("back to the file's texture");
    ImGui::PopID();
  }
  ImGui::EndTable();
}

void blendshapes(EditorState& s) {
  SceneState& sc = s.scene;
  Document& doc = s.doc;
  const auto& names = sc.parts.blendshapes;
  if (names.empty()) {
    ImGui::TextDisabled("The scene has no blendshapes.");
    return;
  }
  const Look defaults;
  ImGui::BeginDisabled(doc.look().blendshapes == defaults.blendshapes);
  if (ImGui::Button("Reset")) resetBlendshapes(s);
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("every weight back to its default");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1.0f);
  ImGui::InputTextWithHint("##bs-filter", "Filter blendshapes", &sc.blendshapeFilter);
  if (sc.blendshapeFilter.size() > 255) sc.blendshapeFilter.resize(255);
  const ImGuiTextFilter filter(sc.blendshapeFilter.c_str());
  if (!ImGui::BeginTable("blendshapes", 2, ImGuiTableFlags_SizingStretchProp)) return;
  ImGui::TableSetupColumn("name", ImGuiTableColumnFlags_WidthStretch, 0.42f);
  ImGui::TableSetupColumn("weight", ImGuiTableColumnFlags_WidthStretch, 0.58f);
  for (const std::string& name : names) {
    if (!filter.PassFilter(name.c_str())) continue;
    ImGui::PushID(name.c_str());
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    ImGui::AlignTextToFramePadding();
    auto it = doc.look().blendshapes.find(name);
    float w = it == doc.look().blendshapes.end() ? 0.0f : it->second;
    auto d = defaults.blendshapes.find(name);
    const bool modified = w != (d == defaults.blendshapes.end() ? 0.0f : d->second);
    if (modified) ImGui::PushStyleColor(ImGuiCol_Text, kModifiedColor);
    ImGui::TextUnformatted(name.c_str());
    if (modified) ImGui::PopStyleColor();
    ImGui::TableSetColumnIndex(1);
    ImGui::SetNextItemWidth(-1.0f);
    // 0..1 by dragging; Ctrl+click types any weight in the look's range (no AlwaysClamp).
    if (relativeSlider("##w", &w, 0.0f, 1.0f, "%.2f", false, false)) {
      Look l = doc.look();
      setBlendshapeWeight(l, name, w);
      if (ImGui::IsAnyItemActive()) doc.beginGesture();  // a drag is one undo step
      doc.applyLook(l);
    }
    if (ImGui::IsItemActivated()) doc.beginGesture();
    if (ImGui::IsItemDeactivated()) doc.endGesture();
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%s\ndrag 0..1, Ctrl+click to type %g..%g", name.c_str(), kMinBlendshapeWeight,
                        kMaxBlendshapeWeight);
    ImGui::PopID();
  }
  ImGui::EndTable();
}

}  // namespace

const char* viewLabel(const std::string& view) {
  if (view == "eye_right") return "right eye";
  if (view == "eye_left") return "left eye";
  if (view == "three_quarter") return "3/4";
  return view.c_str();
}

// The Virtual Light Stage: bake the selected part, or the head's skin, mouth and irises, into the
// cache in the background (app/editor/bake_job.h); A/B against the unbaked shading.
void bakeSection(EditorState& s) {
  BakeJob& job = s.bakeJob;
  const Look& look = s.doc.look();
  ImGui::TextDisabled("%d texels, %d paths/texel (the Bake group of the look)", look.i(P::bake_size),
                      look.i(P::bake_samples));
  ImGui::BeginDisabled(job.running);
  const bool canSelected = !s.scene.selected.empty();
  ImGui::BeginDisabled(!canSelected);
  if (ImGui::Button("Bake selected part")) {
    job.parts = {s.scene.selected};
    job.start = true;
  }
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Bake skin, mouth and irises")) {
    job.parts = {"skin", "teeth", "gums", "iris"};
    job.start = true;
  }
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Renders the parts offline under the light stage's gradient illumination (occlusion,\n"
                      "interreflection, subsurface scattering) and computes their hybrid normal maps.\n"
                      "The maps go to the bake cache; with bake.use the viewport shows them.");
  if (job.running) {
    char overlay[128];
    if (bakeCompilingShaders())  // the maps are written; their shaders compile (bake_job.h)
      std::snprintf(overlay, sizeof overlay, "%s...", job.currentPart.c_str());
    else
      std::snprintf(overlay, sizeof overlay, "%s  %.0f%%  %.2f Mrays/s  ETA %.0f s", job.currentPart.c_str(),
                    job.fraction * 100.0, job.raysPerSecond * 1e-6, job.etaS < 0 ? 0.0 : job.etaS);
    ImGui::ProgressBar(float(job.fraction), ImVec2(-80.0f, 0.0f), overlay);
    ImGui::SameLine();
    if (ImGui::Button("Cancel##bake")) job.cancel = true;
  } else if (!job.status.empty()) {
    if (job.statusIsError) ImGui::TextColored(kWarningColor, "%s", job.status.c_str());
    else ImGui::TextDisabled("%s", job.status.c_str());
  }
  if (!s.scene.parts.bakeNote.empty()) ImGui::TextDisabled("%s", s.scene.parts.bakeNote.c_str());
  if (ImGui::Button("A/B: baked | unbaked")) {
    s.compare.b = look;
    s.compare.b.setI(P::bake_use, look.b(P::bake_use) ? 0 : 1);
    s.compare.hasB = true;
    s.compare.bSource = BSource::Look;
    s.compare.bLabel = look.b(P::bake_use) ? "unbaked" : "baked";
    s.compare.mode = ViewMode::Split;
  }
}

void drawScenePanel(EditorState& s) {
  SceneState& sc = s.scene;
  s.hoveredSlotPart.clear();
  s.hoveredSlot.clear();
  if (ImGui::Button("Open mesh...")) browseOpen(s);
  ImGui::SameLine();
  ImGui::TextDisabled("%s", sc.built ? sc.parts.source.c_str() : "no scene yet");
  if (!sc.parts.unitsNote.empty()) ImGui::TextDisabled("%s", sc.parts.unitsNote.c_str());
  if (!sc.error.empty()) ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "%s", sc.error.c_str());
  if (!sc.built) {
    sc.revealSelected = false;
    return;
  }
  ImGui::BeginChild("scene");
  if (ImGui::CollapsingHeader("Parts", ImGuiTreeNodeFlags_DefaultOpen)) {
    partsTable(s);
    ImGui::Spacing();
    selectedPart(s);
  }
  if (ImGui::CollapsingHeader("Bake (Virtual Light Stage)")) bakeSection(s);
  if (!sc.warnings.empty()) {
    const std::string title = "Warnings (" + std::to_string(sc.warnings.size()) + ")###warnings";
    ImGui::PushStyleColor(ImGuiCol_Text, kWarningColor);
    const bool open = ImGui::CollapsingHeader(title.c_str(), ImGuiTreeNodeFlags_DefaultOpen);
    ImGui::PopStyleColor();
    if (open) {
      ImGui::PushTextWrapPos(0.0f);
      for (const std::string& w : sc.warnings) ImGui::BulletText("%s", w.c_str());
      ImGui::PopTextWrapPos();
    }
  }
  const std::string bsTitle = "Blendshapes (" + std::to_string(sc.parts.blendshapes.size()) + ")###blendshapes";
  if (ImGui::CollapsingHeader(bsTitle.c_str(), ImGuiTreeNodeFlags_DefaultOpen)) blendshapes(s);
  ImGui::EndChild();
  sc.revealSelected = false;  // shown (the tab was selected for it)
}

}  // namespace eyetooth::editor
