#include "app/editor/viewport.h"

#include <imgui.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "app/editor/camera_controls.h"
#include "app/editor/editor_actions.h"
#include "app/editor/parts_panel.h"
#include "app/editor/scene_actions.h"
#include "render/core/cache_dir.h"
#include "render/core/camera.h"
#include "render/core/framing.h"
#include "render/core/image.h"
#include "render/core/interaction.h"
#include "render/core/preset.h"
#include "render/gl/gl_context.h"
#include "render/gl/shader_program.h"

namespace eyetooth::editor {

namespace {

bool comparing(const EditorState& s) { return s.compare.hasB && s.compare.mode != ViewMode::A; }

// B's name over the viewport; the reference's with its progress.
std::string bLabel(const EditorState& s) {
  if (!referenceIsB(s.compare)) return s.compare.bLabel;
  return "reference (path traced)  " + referenceStatusText(s.compare.reference);
}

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
  ImGui::SameLine();
  bool reference = referenceIsB(c);
  if (ImGui::Checkbox("Reference B", &reference)) setReferenceB(s, reference);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("B = the path-traced reference of the current look (CPU, in the background;\n"
                      "it refines as samples arrive and restarts when the look changes)");
  if (c.hasB && !referenceIsB(c)) {
    ImGui::SameLine();
    ImGui::TextDisabled("B: %s", c.bLabel.c_str());
  }
  if (c.mode == ViewMode::Difference && c.hasB) {
    ImGui::SameLine();
    ImGui::SetNextItemWidth(120.0f);
    ImGui::SliderFloat("gain", &c.diffGain, 1.0f, 64.0f, "x%.0f", ImGuiSliderFlags_Logarithmic);
  }
}

// The camera views and picking: the scene's row of the toolbar.
void sceneToolbar(EditorState& s) {
  ImGui::BeginDisabled(!s.scene.built);
  ImGui::AlignTextToFramePadding();
  ImGui::TextDisabled("view");
  for (const std::string& v : viewNames()) {
    ImGui::SameLine();
    if (ImGui::Button(viewLabel(v)))
      if (auto e = frameView(s, v); !e.empty()) showMessage(s, e, true);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("frame the %s (camera.position and target)", viewLabel(v));
  }
  ImGui::SameLine();
  ImGui::TextDisabled("|");
  ImGui::SameLine();
  ImGui::Checkbox("gate", &s.resolutionGate);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Resolution gate: the frame of the export's size (File > Export Turntable)");
  ImGui::SameLine();
  ImGui::Checkbox("pick", &s.scene.pickMode);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("a click selects the part under the cursor (Alt+click always does); "
                      "clicking again selects the one behind it");
  ImGui::EndDisabled();
  if (!s.scene.selected.empty()) {
    ImGui::SameLine();
    ImGui::TextDisabled("selected: %s", s.scene.selected.c_str());
  }
}

// A click without a drag, in pick mode or with Alt: the part under the cursor.
void pickAtCursor(EditorState& s, ImVec2 origin, ImVec2 size) {
  const ImVec2 m = ImGui::GetIO().MouseClickedPos[ImGuiMouseButton_Left];
  const double px = m.x - origin.x, py = m.y - origin.y;
  if (px < 0 || py < 0 || px >= size.x || py >= size.y || !s.scene.built) return;
  const Camera cam = Camera::fromLook(gatedLook(s.doc.look(), s.gate));
  glm::dvec3 o, d;
  cam.primaryRay(px, py, std::max(1, int(size.x)), std::max(1, int(size.y)), o, d);
  pickPartAt(s, glm::vec3(o), glm::vec3(d), glm::vec2(float(px), float(py)));
}

void navigate(EditorState& s, ImVec2 origin, ImVec2 size) {
  const ImGuiIO& io = ImGui::GetIO();
  SceneState& sc = s.scene;
  if (ImGui::IsItemActivated()) {
    s.doc.beginGesture();
    sc.pressPicks = io.MouseClicked[ImGuiMouseButton_Left] && (sc.pickMode || io.KeyAlt) && !io.KeyShift && !io.KeyCtrl;
    sc.pressMoved = false;
  }
  if (ImGui::IsItemActive() && (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f)) {
    const bool pan = io.MouseDown[ImGuiMouseButton_Middle] || (io.MouseDown[ImGuiMouseButton_Left] && io.KeyShift);
    const bool zoom = io.MouseDown[ImGuiMouseButton_Right] || (io.MouseDown[ImGuiMouseButton_Left] && io.KeyCtrl);
    ImVec2 delta = io.MouseDelta;
    // A press that may be a pick orbits only once it has moved past the drag threshold
    // (then by all of its movement), so a click does not nudge the camera.
    if (sc.pressPicks && !sc.pressMoved && !pan && !zoom) {
      if (ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
        sc.pressMoved = true;
        delta = ImGui::GetMouseDragDelta(ImGuiMouseButton_Left);
      } else {
        delta = ImVec2(0, 0);
      }
    }
    if (delta.x != 0.0f || delta.y != 0.0f) {
      Look l = s.doc.look();
      if (pan) panCamera(l, delta.x, delta.y, size.y);
      else if (zoom) zoomCamera(l, -delta.y * 0.05f);
      else if (io.MouseDown[ImGuiMouseButton_Left]) orbitCamera(l, delta.x, delta.y);
      s.doc.applyLook(l);
    }
  }
  if (ImGui::IsItemHovered() && (sc.pickMode || io.KeyAlt) && !ImGui::IsItemActive())
    ImGui::SetMouseCursor(ImGuiMouseCursor_Hand);
  if (ImGui::IsItemDeactivated()) {
    s.doc.endGesture();
    if (sc.pressPicks && !sc.pressMoved) pickAtCursor(s, origin, size);
    sc.pressPicks = false;
  }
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

// The export's frame: the outside dimmed, a thin border, its size in the corner.
void drawGate(const EditorState& s, ImDrawList* dl, ImVec2 origin, ImVec2 size) {
  const GateLayout& g = s.gate;
  const ImVec2 a(origin.x + g.x0 * size.x, origin.y + g.y0 * size.y), b(origin.x + g.x1 * size.x, origin.y + g.y1 * size.y);
  const ImVec2 end(origin.x + size.x, origin.y + size.y);
  const ImU32 dim = IM_COL32(0, 0, 0, 150);
  if (a.x > origin.x) dl->AddRectFilled(origin, ImVec2(a.x, end.y), dim);
  if (b.x < end.x) dl->AddRectFilled(ImVec2(b.x, origin.y), end, dim);
  if (a.y > origin.y) dl->AddRectFilled(ImVec2(a.x, origin.y), ImVec2(b.x, a.y), dim);
  if (b.y < end.y) dl->AddRectFilled(ImVec2(a.x, b.y), ImVec2(b.x, end.y), dim);
  dl->AddRect(a, b, IM_COL32(255, 255, 255, 130), 0.0f, 0, 1.0f);
  char label[64];
  std::snprintf(label, sizeof label, "%dx%d", s.exportJob.width, s.exportJob.height);
  dl->AddText(ImVec2(a.x + 6, b.y - ImGui::GetTextLineHeight() - 4), IM_COL32(255, 255, 255, 150), label);
}

// The selected part: its world bounds projected to a screen rectangle, and its name.
void selectionOutline(const EditorState& s, ImDrawList* dl, ImVec2 origin, ImVec2 size) {
  const SceneState& sc = s.scene;
  const int k = findPart(sc, sc.selected);
  if (k < 0 || size_t(k) >= sc.boundsMin.size() || !sc.parts.parts[size_t(k)].visible) return;
  const Camera cam = Camera::fromLook(gatedLook(s.doc.look(), s.gate));
  const glm::mat4 vp = cam.projection(size.x / std::max(size.y, 1.0f)) * cam.view();
  const glm::vec3 lo = sc.boundsMin[size_t(k)], hi = sc.boundsMax[size_t(k)];
  ImVec2 a(1e30f, 1e30f), b(-1e30f, -1e30f);
  for (int c = 0; c < 8; ++c) {
    const glm::vec4 p = vp * glm::vec4(c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z, 1.0f);
    if (p.w <= 1e-6f) return;  // a corner behind the camera: no sensible rectangle
    const float x = origin.x + (p.x / p.w * 0.5f + 0.5f) * size.x, y = origin.y + (0.5f - p.y / p.w * 0.5f) * size.y;
    a = ImVec2(std::min(a.x, x), std::min(a.y, y));
    b = ImVec2(std::max(b.x, x), std::max(b.y, y));
  }
  dl->PushClipRect(origin, ImVec2(origin.x + size.x, origin.y + size.y), true);
  dl->AddRect(a, b, IM_COL32(255, 190, 90, 200), 2.0f, 0, 1.5f);
  overlayText(dl, ImVec2(std::max(a.x, origin.x + 6), std::max(a.y - ImGui::GetTextLineHeight() - 4, origin.y + 6)),
              IM_COL32(255, 210, 140, 255), sc.selected.c_str());
  dl->PopClipRect();
}

void writeScreenshot(EditorState& s, ViewportRenderers& r) {
  const std::string path = s.screenshotPath;
  s.screenshotPath.clear();
  try {
    const Image img = rgbOf(comparing(s) ? r.compare.read() : r.a.readDisplay());  // opaque: RGB, as `render`
    writeImage(path, img);
    showMessage(s, "screenshot " + path + " (" + std::to_string(img.width) + "x" + std::to_string(img.height) + ")");
  } catch (const std::exception& e) {
    showMessage(s, std::string("screenshot failed: ") + e.what(), true);
  }
}

// Copies `src` into what the viewport shows (r.shownA).
void copyInto(Texture2D& dst, const Texture2D& src) {
  if (dst.width() != src.width() || dst.height() != src.height() || dst.format() != src.format())
    dst = Texture2D(src.format(), src.width(), src.height());
  glCopyImageSubData(src.id(), GL_TEXTURE_2D, 0, 0, 0, 0, dst.id(), GL_TEXTURE_2D, 0, 0, 0, 0, src.width(),
                     src.height(), 1);
}

// A view's frame of `look` at w×h just completed: a copy of it is what shows (a frame in steps
// never shows half-drawn), and what it shows is remembered.
void tookFrame(ViewportRenderers::ShownFrame& f, Texture2D& shown, Renderer& view, const Look& look, int w, int h) {
  copyInto(shown, view.displayTexture());
  f.environment = view.environment().generation();
  f.look = look;
  f.width = w;
  f.height = h;
  f.valid = true;
}

}  // namespace

// `interacting`: an interaction frame (render/core/interaction.h): its look; its time (renderMs,
// interactionRendered) and the UI frame's adapt the next one's size (the main loop).
const Texture2D& renderViewport(EditorState& s, ViewportRenderers& r, int w, int h, bool interacting) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  bool rendered = false;
  // What the viewport shows when this UI frame draws nothing new.
  auto shown = [&]() -> const Texture2D& { return comparing(s) ? r.compare.output() : r.shownA; };
  // Before returning: when this UI frame drew anything, its time (and whether it was an
  // interaction frame, which the main loop records with the rest of the UI frame).
  auto timeRendered = [&] {
    if (!rendered) return;
    glFinish();
    r.renderMs = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    if (interacting) r.interactionRendered = true;
  };
  // While a turntable export runs it owns the GL time (one frame per UI frame): the
  // viewport keeps showing its last image.
  if (s.exportJob.running && r.frameA.valid) return shown();
  auto viewLook = [&](const Look& l) { return interacting ? interactionLook(gatedLook(l, s.gate)) : gatedLook(l, s.gate); };
  const Look lookA = viewLook(s.doc.look());  // the resolution gate may widen the view
  // Interaction frames draw big meshes' preview triangles (Renderer::setPreviewGeometry); the
  // refined, antialiased and screenshot frames their full lists.
  r.a.setPreviewGeometry(interacting);
  r.b.setPreviewGeometry(interacting);
  // A scene whose textures are not all there yet (its first frame, a new head's maps: read and
  // prepared on a worker) is not drawn: a frame of it would wait for them on this thread. A
  // screenshot waits (the frame below does).
  r.sceneLoading = false;  // (also when prepareScene throws)
  const bool complete = !s.screenshotPath.empty() || r.a.prepareScene(lookA);
  // The textures' warnings (a file that could not be read: a checker) come with them, after the
  // scene's build reported its own (syncScene).
  if (complete && s.screenshotPath.empty())
    if (std::vector<std::string> w = r.a.sceneWarnings(); w != s.scene.warnings) s.scene.warnings = std::move(w);
  r.sceneLoading = !complete;
  if (r.sceneLoading) return shown();
  // A first start's shader variants compile in the warm-up's processes (shader_warmup.h): a
  // frame now would compile them again, here, on the UI thread. A screenshot does not wait.
  // So do a bake's maps, whose variants compile in its warm-up's processes (bake_job.h).
  if (s.screenshotPath.empty() && r.shadersCompiling()) return shown();
  // The pupil adapts in real time (spec 1.5): advance it by the wall time since the last
  // frame (the first frame settles it) and re-render while it still moves.
  const double now = std::chrono::duration<double>(t0.time_since_epoch()).count();
  const double dt = r.lastPupilUpdate < 0.0 ? -1.0 : std::min(now - r.lastPupilUpdate, 0.25);
  r.lastPupilUpdate = now;
  const double pupilBefore = r.a.pupilDiameterMm();
  r.a.updatePupil(lookA, dt);
  const bool pupilMoving = std::abs(r.a.pupilDiameterMm() - pupilBefore) > 1e-3;
  if (!s.screenshotPath.empty()) {  // a screenshot shows the current environment, never the previous one
    const bool finishedA = r.a.environment().finish();
    const bool finishedB = r.b.environment().finish();
    if (finishedA || finishedB) r.invalidate();
  }
  // A texture made in the background is done, or a new environment finished its prefilter
  // steps (~30 ms of them per frame, the last image up meanwhile): render again to show it.
  r.a.environment().advance();
  const bool texturesArrived = r.a.texturesReady() || r.a.environment().generation() != r.frameA.environment;
  // At rest (not comparing, no screenshot): frames in steps over several UI frames, begun again
  // for another look or size (the Renderer begins one again itself for a new environment or
  // texture), then the antialiasing's.
  // The A/B views refine in steps too (A first, then B), the last complete pair compared
  // meanwhile; only without them does the viewport antialias at rest.
  const bool stepped = !interacting && s.screenshotPath.empty();
  const bool atRest = stepped && !comparing(s);
  // For A's frames, or B's (its own measurements: B's first frame has none, A's time then).
  auto refinedBands = [&](const Renderer& view, const Look& look) {
    const double last = view.steppedFrameMs() > 0.0 ? view.steppedFrameMs() : r.a.steppedFrameMs();
    // ~0.7 of a frame is its surface pass
    const int bands = last > 0.0 ? std::clamp(int(std::ceil(0.7 * last / ViewportRenderers::kBandMs)), 1, 16) : 8;
    // Another framing (nothing measured: bands cut by the band prior, a guess from the parts'
    // bounds) twice as many, so the one through the eyes stays near the budget too; the next
    // frame cuts them by the measured cost.
    return view.hasBandMeasurement(look, h) ? bands : std::min(2 * bands, 24);
  };
  // What the UI frame has left after the scene's rebuild and the environment's step.
  auto stepBudget = [&r] {
    const double spentMs = std::chrono::duration<double, std::milli>(Clock::now() - r.uiFrameStart).count();
    return std::max(ViewportRenderers::kFrameStepMs - spentMs, 1.0);
  };
  // A screenshot is the plain frame, as `eyetooth render` makes it: not the last jittered one;
  // so is what the A/B views compare (B is never jittered).
  if ((!s.screenshotPath.empty() || comparing(s)) && r.aaSamples > 1) r.frameA.valid = false;
  if (!r.frameA.shows(lookA, w, h) || pupilMoving || texturesArrived) {
    r.frameA.valid = false;
    if (!r.interactionWarm && !interacting) {
      // Once, before the first full frame: an interaction frame, so the programs of its look
      // (shadow.quality = fast variants, render/core/interaction.h) compile at startup and not
      // as a stall when the first drag begins.
      // It is also the first image up (the viewport scales it) while the first full frame
      // refines, and its time sets the first drag's size (InteractionScale::settle).
      // One of its steps per UI frame: its first-time costs (program builds, llvmpipe's shader
      // variants, the shadow maps' storage) were 270 ms in one frame; its surface pass is in
      // bands and their parts' draws in calls (RenderOptions::surfaceMsPerStep), so a step is at
      // most ~45 ms (warm caches; it was 70-80 with one band).
      // A screenshot runs them all at once and goes on to its own frame.
      const bool whole = !s.screenshotPath.empty();
      r.warming = true;
      if (!whole && r.prebuildAhead > 0 && !r.a.framePending()) return shown();  // its programs first (drawViewport)
      if (r.verbose && !whole && !r.a.framePending())
        std::fprintf(stderr, "eyetooth: edit: the warm-up frame begins, %zu of the warm-up's programs left to build\n",
                     r.prebuildAhead);
      // Textures uploaded (or an environment's step) took this UI frame: the next one, but
      // never more than a few frames later.
      if (!whole && stepBudget() < 0.5 * ViewportRenderers::kFrameStepMs && r.warmDeferred < 3) {
        ++r.warmDeferred;
        return shown();
      }
      r.warmDeferred = 0;
      const InteractionFrame f = r.interaction.frame(w, h);
      const Look warmLook = interactionLook(lookA);
      r.a.setPreviewGeometry(true);  // as the interaction frames it stands for
      if (!r.a.framePendingFor(warmLook, f.width, f.height)) {
        // In bands (cut by the band prior), as a refined frame: at the start divisor (2: a
        // quarter of the viewport's pixels) its surface pass in one step was 70-80 ms.
        r.a.beginFrame(warmLook, f.width, f.height, ViewportRenderers::kWarmFrameBands);
        r.warmMs = 0.0;
      }
      bool warmed = false;
      do {
        const auto w0 = Clock::now();
        warmed = r.a.stepFrame();
        glFinish();
        r.warmMs += std::chrono::duration<double, std::milli>(Clock::now() - w0).count();
      } while (whole && !warmed);
      r.a.setPreviewGeometry(false);
      if (!warmed) return shown();
      r.warming = false;
      copyInto(r.shownA, r.a.displayTexture());
      r.interaction.settle(r.warmMs, f.divisor);
      r.interactionWarm = true;
      r.shaders.get({"post_fullscreen.vert", "post_accumulate.frag", {}});  // the antialiasing's, compiled now too
      if (!whole) return shown();  // the refined frame begins with the next UI frame
    }
    bool complete = true;
    if (stepped) {
      if (!r.a.framePendingFor(lookA, w, h)) r.a.beginFrame(lookA, w, h, refinedBands(r.a, lookA));
      complete = r.a.advanceFrame(stepBudget());
    } else {
      r.a.render(lookA, w, h);
    }
    if (complete) {
      tookFrame(r.frameA, r.shownA, r.a, lookA, w, h);
      rendered = true;
      // The refined frame is the antialiasing's first sample; other frames have none.
      r.aaSamples = atRest ? 1 : 0;
      if (atRest) r.accumulate.add(r.shaders, r.a.displayTexture(), 0);
    }
  } else if (atRest && r.antialiasing() && !r.a.texturesPending() && !r.environmentPending() && !s.bakeJob.running) {
    // Shown and at rest: antialiasing, one frame jittered by a sub-pixel offset after another
    // (in steps, as the refined frame), each averaged into the image shown. The lowest priority:
    // it waits while textures, an environment or a bake are made on the two cores.
    const glm::vec2 jitter = accumulationJitter(r.aaSamples);
    if (!r.a.framePendingFor(lookA, w, h, jitter)) r.a.beginFrame(lookA, w, h, refinedBands(r.a, lookA), jitter);
    if (r.a.advanceFrame(stepBudget())) {
      r.accumulate.add(r.shaders, r.a.displayTexture(), r.aaSamples++);
      copyInto(r.shownA, r.accumulate.mean());
    }
  }
  if (!comparing(s)) {
    timeRendered();
    return r.shownA;
  }
  const CompareMode mode = s.compare.mode == ViewMode::Difference ? CompareMode::Difference : CompareMode::Split;
  if (referenceIsB(s.compare)) {  // B is traced in the background (stepReference)
    r.compare.run(r.shaders, r.shownA, referenceTexture(r.reference), mode, s.compare.split, s.compare.diffGain);
    timeRendered();
    return r.compare.output();
  }
  const Look lookB = viewLook(s.compare.b);
  // B's work in a UI frame only while this much of the frame's budget is left: its scene's
  // build (48 ms the first time) in a UI frame where A ran nothing, its pupil and first
  // environment (~60 ms from the disk cache) and each step in half a frame's room.
  auto roomForB = [&](double fraction = 0.5) { return stepBudget() >= fraction * ViewportRenderers::kFrameStepMs; };
  r.b.environment().advance();
  if (!r.frameB.shows(lookB, w, h) || r.b.texturesReady() || r.b.environment().generation() != r.frameB.environment) {
    r.frameB.valid = false;
    bool completeB = false;
    // B's file, when A holds it: B imports nothing (on the UI thread: a 500k-triangle OBJ's
    // import would be a 0.4 s frame) and draws the same preview triangles while moving.
    if (const SceneAssetRequest req = sceneAssetRequest(lookB);
        !req.key.empty() && !r.b.hasSceneAsset(req.key) && r.a.hasSceneAsset(req.key))
      r.b.adoptSceneAsset(r.a.sceneAsset());
    if (!stepped) {
      r.b.updatePupil(lookB, -1.0);
      r.b.render(lookB, w, h);
      completeB = true;
    } else if (r.frameA.valid && roomForB(0.9) && r.b.prepareScene(lookB) && roomForB()) {
      // After A's frame, in the room the UI frame has left (advanceFrame runs at least one step).
      if (!r.b.framePendingFor(lookB, w, h)) {
        if (!r.b.hasBandMeasurement(lookB, h) && r.a.hasBandMeasurement(lookB, h)) r.b.adoptStepTimes(r.a);
        r.b.updatePupil(lookB, -1.0);  // (B's first: its environment, ~60 ms from the disk cache)
        r.b.beginFrame(lookB, w, h, refinedBands(r.b, lookB));
      }
      if (roomForB()) completeB = r.b.advanceFrame(stepBudget());
    }
    if (completeB) {
      tookFrame(r.frameB, r.shownB, r.b, lookB, w, h);
      rendered = true;
    }
  }
  // Until B has a frame of this size, A alone.
  if (r.shownB.width() != r.shownA.width() || r.shownB.height() != r.shownA.height()) return r.shownA;
  r.compare.run(r.shaders, r.shownA, r.shownB, mode, s.compare.split, s.compare.diffGain);
  timeRendered();
  return r.compare.output();
}

void syncScene(EditorState& s, ViewportRenderers& r) {
  SceneBuildHooks h;
  h.hasAsset = [&r](const std::string& key) { return r.a.hasSceneAsset(key); };
  h.adoptAsset = [&r](LoadedSceneAsset l) { r.a.adoptSceneAsset(std::move(l)); };
  h.build = [&r](const Look& look) -> const SceneParts& { return r.a.sceneParts(look); };
  h.warnings = [&r] { return r.a.sceneWarnings(); };
  syncScene(s, r.meshImports, h);
  if (!s.screenshotPath.empty() && !s.scene.loadingMesh.empty()) {  // a screenshot shows the current look
    r.meshImports.wait();
    syncScene(s, r.meshImports, h);
  }
}

namespace {

std::string programRecordPath() {
  const std::string dir = eyetoothCacheDir("programs");
  return dir.empty() ? "" : dir + "/editor.txt";
}

}  // namespace

void loadProgramRecord(ViewportRenderers& r) {
  const std::string path = programRecordPath();
  if (path.empty()) return;
  for (std::string& key : readProgramRecords({path}, kMaxProgramRecord)) r.prebuild.push_back(std::move(key));
}

void saveProgramRecord(const ViewportRenderers& r) {
  const std::string path = programRecordPath();
  if (path.empty()) return;
  const std::vector<std::string> keys = r.shaders.usedKeys();
  // A session that drew no frame (a script that failed at once, a window closed while the
  // textures loaded) keeps the last record: an empty one would make the next start build its
  // programs in its first frames again.
  if (keys.empty()) return;
  try {
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());
    writeProgramRecord(path, keys, kMaxProgramRecord);
  } catch (const std::exception&) {
    // A cache: the next start builds its programs in its first frames instead.
  }
}

void prebuildPrograms(ViewportRenderers& r, double budgetMs) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  while (!r.prebuild.empty() && std::chrono::duration<double, std::milli>(Clock::now() - start).count() < budgetMs) {
    r.shaders.prebuild(r.prebuild.front());  // (one that no longer builds is dropped too)
    r.prebuild.pop_front();
    if (r.prebuildAhead > 0) --r.prebuildAhead;
  }
}

namespace {

// At the first UI frame, with the viewport's size known: the warm-up's processes when this GL
// driver (a software one), executable and shader text have no stamp; then, each frame, whether
// they ended.
void stepShaderWarmup(ViewportRenderers& r, BakeJob& bake, const Look& look, int w, int h, bool verbose) {
  namespace fs = std::filesystem;
  if (r.warmup.state() == ShaderWarmup::State::NotStarted) {
    const GlInfo gl = queryGlInfo();
    const bool helps = r.shaderWarmup && shaderWarmupHelps(gl.renderer);
    const std::string stamp = helps ? shaderWarmupStampPath(gl.renderer, gl.version, r.shaders.sources()) : "";
    // A bake's maps get a warm-up of their own (bake_job.h), keyed by this stamp.
    bake.warmStamp = stamp;
    bake.glRenderer = gl.renderer;
    bake.warmKnown = true;
    std::vector<std::vector<std::string>> commands;
    std::string log;
    std::error_code ec;
    // A stamp outlives Mesa's cache when that is cleared: then it warms again.
    if (!stamp.empty() && !r.mesaCacheHadEntries) dropWarmupStamps(stamp);  // (the bakes' too)
    if (!stamp.empty() && !fs::exists(stamp, ec)) {
      try {
        const std::string preset = saveWarmupLook(stamp, "warm-look.json", look);
        const fs::path dir = fs::path(preset).parent_path();
        // The children's programs: a first start has no record of its own, and after a new build
        // or a changed shader the last session's may name programs that are no more.
        r.warmupRecords.clear();
        for (const char* name : {"warm-programs-full.txt", "warm-programs-interaction.txt"}) {
          r.warmupRecords.push_back((dir / name).string());
          fs::remove(r.warmupRecords.back(), ec);  // a record of another start's children
        }
        commands = warmupCommands(preset, w, h, gl.renderer, r.warmupRecords);
        log = (dir / "warm.log").string();
      } catch (const std::exception& e) {
        std::fprintf(stderr, "eyetooth: edit: warning: shader warm-up: %s\n", e.what());
      }
    }
    r.warmup.start(commands, commands.empty() ? "" : stamp, log, warmupEnvironment());
    if (r.warmup.state() == ShaderWarmup::State::Failed)
      std::fprintf(stderr, "eyetooth: edit: warning: shader warm-up: %s (the first frames compile here)\n",
                   r.warmup.error().c_str());
    else if (verbose && r.warmup.state() == ShaderWarmup::State::Running)
      std::fprintf(stderr, "eyetooth: edit: first start on %s: compiling shaders in 2 processes (%s)\n",
                   gl.renderer.c_str(), log.c_str());
    return;
  }
  const bool wasRunning = r.warmup.state() == ShaderWarmup::State::Running;
  const ShaderWarmup::State now = r.warmup.poll();
  if (wasRunning && now != ShaderWarmup::State::Running && !r.warmupRecords.empty()) {
    // Built ahead of the warm-up frame (prebuildPrograms), in front of the last session's record,
    // so that its steps find them built.
    std::vector<std::string> keys = takeProgramRecords(r.warmupRecords, kMaxProgramRecord);
    const std::set<std::string> children(keys.begin(), keys.end());
    for (std::string& key : r.prebuild)
      if (!children.count(key)) keys.push_back(std::move(key));
    r.prebuildAhead = children.size();
    r.prebuild.assign(std::make_move_iterator(keys.begin()), std::make_move_iterator(keys.end()));
    if (verbose) std::fprintf(stderr, "eyetooth: edit: %zu programs the warm-up used, built ahead\n", r.prebuildAhead);
    r.warmupRecords.clear();
  }
  if (wasRunning && now == ShaderWarmup::State::Failed)
    std::fprintf(stderr, "eyetooth: edit: warning: shader warm-up: %s (the first frames compile here)\n",
                 r.warmup.error().c_str());
  else if (wasRunning && now == ShaderWarmup::State::Done && verbose)
    std::fprintf(stderr, "eyetooth: edit: shaders compiled in %.1f s\n", r.warmup.elapsedS());
}

}  // namespace

void drawViewport(EditorState& s, ViewportRenderers& r) {
  r.uiFrameStart = std::chrono::steady_clock::now();
  toolbar(s);
  if (referenceIsB(s.compare)) drawReferenceToolbar(s);
  sceneToolbar(s);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
  // While a drag edits the look, the interaction frame (render/core/interaction.h: fewer
  // pixels) keeps software GL interactive; at rest (and for screenshots) the viewport
  // refines to its full pixel size on the next frame.
  int w = std::clamp(int(avail.x * scale.x), 1, kMaxImageDim);
  int h = std::clamp(int(avail.y * scale.y), 1, kMaxImageDim);
  const ExportJob& job = s.exportJob;
  s.gate = s.resolutionGate ? resolutionGate(std::max(avail.x, 1.0f) / std::max(avail.y, 1.0f),
                                             float(std::max(job.width, 1)) / float(std::max(job.height, 1)))
                            : GateLayout();
  stepReference(s, r.reference, w, h);  // the viewport's full size, also during a drag
  const bool interacting = s.doc.inGesture() && s.screenshotPath.empty();
  if (interacting) {
    const InteractionFrame f = r.interaction.frame(w, h);
    w = f.width;
    h = f.height;
  }
  stepShaderWarmup(r, s.bakeJob, s.doc.look(), w, h, r.verbose);
  const ImVec2 size(std::max(avail.x, 1.0f), std::max(avail.y, 1.0f));
  r.width = w;
  r.height = h;
  s.scene.aspect = size.x / size.y;
  // Programs built ahead (`prebuild`): while the scene's textures are read (~85 ms of builds from
  // Mesa's cache at startup), while a warm-up runs, and before the warm-up frame, which waits for
  // the warm-up's (built in its steps, a first start's took 70 ms before the first draw of one);
  // the rest after it, and during a drag, in less of each UI frame. Not in a first UI frame that
  // starts none of those (it has ImGui's own first costs, ~60 ms).
  const bool warmingShaders = r.warmup.state() == ShaderWarmup::State::Running;
  if (!r.prebuild.empty() && (r.sceneLoading || warmingShaders || r.warming || r.interactionWarm))
    prebuildPrograms(r, r.interactionWarm || interacting ? 10.0 : 30.0);
  // While a turntable export runs, the viewport renders nothing (renderViewport).
  if (!s.exportJob.running) syncScene(s, r);
  ImDrawList* dl = ImGui::GetWindowDrawList();

  const Texture2D* tex = nullptr;
  if (!s.scene.loadingMesh.empty()) {
    // A mesh file is being imported on the worker (syncScene): the last image stays up.
    if (r.frameA.valid) tex = &r.shownA;
  } else {
    try {
      tex = &renderViewport(s, r, w, h, interacting);
      if (tex->id() == 0) tex = nullptr;  // nothing drawn yet (the scene's textures, the warm-up frame's steps)
      r.renderError.clear();
    } catch (const std::exception& e) {
      r.renderError = e.what();
      r.sceneLoading = r.warming = false;  // an error is shown, not "loading"; nothing to wait for
    }
  }
  s.viewportLoading = !s.scene.loadingMesh.empty() || r.sceneLoading || r.warming || warmingShaders;
  if (tex) {
    // Opaque (its alpha is coverage of an opaque background): without ImGui's blending llvmpipe
    // reads nothing back under it (~0.4 ms of the ~12 ms a 1600×900 window's UI draws).
    dl->AddCallback([](const ImDrawList*, const ImDrawCmd*) { glDisable(GL_BLEND); }, nullptr);
    dl->AddImage(texId(*tex), origin, ImVec2(origin.x + size.x, origin.y + size.y), ImVec2(0, 1), ImVec2(1, 0));
    dl->AddCallback(ImDrawCallback_ResetRenderState, nullptr);
  } else if (s.viewportLoading)  // the first scene is still being read or drawn
    dl->AddRectFilled(origin, ImVec2(origin.x + size.x, origin.y + size.y), IM_COL32(28, 28, 30, 255));
  else dl->AddRectFilled(origin, ImVec2(origin.x + size.x, origin.y + size.y), IM_COL32(40, 10, 10, 255));

  if (s.resolutionGate) drawGate(s, dl, origin, size);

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
    const std::string bText = "B  " + bLabel(s);
    const float bw = ImGui::CalcTextSize(bText.c_str()).x;
    overlayText(dl, ImVec2(origin.x + size.x - bw - 10, origin.y + 8), IM_COL32(255, 255, 255, 255), bText.c_str());
  } else if (comparing(s)) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "|A - B| x%.0f   (B: %s)", s.compare.diffGain, bLabel(s).c_str());
    overlayText(dl, ImVec2(origin.x + 10, origin.y + 8), IM_COL32(255, 255, 255, 255), buf);
  }

  ImGui::SetCursorScreenPos(origin);
  ImGui::InvisibleButton("navigate", size,
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                             ImGuiButtonFlags_MouseButtonMiddle);
  navigate(s, origin, size);
  selectionOutline(s, dl, origin, size);
  s.viewportRect = glm::vec4(origin.x, origin.y, origin.x + size.x, origin.y + size.y);

  const char* hint = "drag: orbit   shift/middle-drag: pan   wheel, right-drag: zoom   alt+click: select";
  const ImVec2 hs = ImGui::CalcTextSize(hint);
  dl->AddText(ImVec2(origin.x + size.x - hs.x - 10, origin.y + size.y - hs.y - 8), IM_COL32(255, 255, 255, 90), hint);
  float y = origin.y + size.y - ImGui::GetTextLineHeight() - 8.0f;
  if (!r.renderError.empty()) {
    overlayText(dl, ImVec2(origin.x + 10, y), IM_COL32(255, 120, 110, 255), r.renderError.c_str());
    y -= ImGui::GetTextLineHeight() + 6.0f;
  }
  if (warmingShaders) {
    char line[160];
    std::snprintf(line, sizeof line, "compiling shaders for this GL driver (its first start here)... %.0f s",
                  r.warmup.elapsedS());
    overlayText(dl, ImVec2(origin.x + 10, y), IM_COL32(255, 255, 255, 220), line);
    y -= ImGui::GetTextLineHeight() + 6.0f;
  }
  if (r.prebuildAhead > 0 && !warmingShaders) {
    overlayText(dl, ImVec2(origin.x + 10, y), IM_COL32(255, 255, 255, 220), "building shaders...");
    y -= ImGui::GetTextLineHeight() + 6.0f;
  }
  if (bakeCompilingShaders()) {  // the last image stays up meanwhile
    overlayText(dl, ImVec2(origin.x + 10, y), IM_COL32(255, 255, 255, 220), "compiling shaders for the baked maps...");
    y -= ImGui::GetTextLineHeight() + 6.0f;
  }
  if (r.a.texturesPending()) {  // the last image stays up meanwhile
    overlayText(dl, ImVec2(origin.x + 10, y), IM_COL32(255, 255, 255, 220),
                r.a.partTexturesPending() ? "loading textures..." : "generating eye textures...");
    y -= ImGui::GetTextLineHeight() + 6.0f;
  }
  if (r.refining()) {  // the last image stays up meanwhile
    overlayText(dl, ImVec2(origin.x + 10, y), IM_COL32(255, 255, 255, 160), "refining...");
    y -= ImGui::GetTextLineHeight() + 6.0f;
  }
  if (!s.scene.loadingMesh.empty()) {
    const std::string line = "loading " + std::filesystem::path(s.scene.loadingMesh).filename().string() + "...";
    overlayText(dl, ImVec2(origin.x + 10, y), IM_COL32(255, 255, 255, 220), line.c_str());
    y -= ImGui::GetTextLineHeight() + 6.0f;
  }
  if (r.environmentPending()) {  // the file is read on a worker, then prefiltered in steps
    overlayText(dl, ImVec2(origin.x + 10, y), IM_COL32(255, 255, 255, 220),
                r.environmentLoading() ? "loading the environment..." : "prefiltering the environment...");
    y -= ImGui::GetTextLineHeight() + 6.0f;
  }
  // A map that failed to load (the previous one stays up), or one whose NaN/Inf texels were replaced.
  auto environmentLine = [&](const std::string& text, const char* prefix, ImU32 colour) {
    if (text.empty()) return;
    overlayText(dl, ImVec2(origin.x + 10, y), colour, (prefix + text).c_str());
    y -= ImGui::GetTextLineHeight() + 6.0f;
  };
  environmentLine(r.a.environment().error(), "environment (previous map kept): ", IM_COL32(255, 120, 110, 255));
  environmentLine(r.a.environment().warning(), "environment: ", IM_COL32(255, 210, 120, 255));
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
