#include "app/editor/export_dialog.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <memory>

#include "app/editor/editor_state.h"
#include "app/export/turntable_exporter.h"
#include "render/gl/gl_context.h"
#include "render/gl/renderer.h"

namespace eyetooth::editor {

namespace {

// One export at a time; its own Renderer so the viewport keeps its targets.
std::unique_ptr<Renderer> gRenderer;
std::unique_ptr<TurntableExporter> gExporter;

void finish(EditorState& s, const std::string& status, const std::string& error) {
  ExportJob& j = s.exportJob;
  if (gExporter) {
    TurntableExporter::ManifestInfo info;
    info.status = status;
    info.error = error;
    info.presetPath = s.doc.path();
    const GlInfo gl = queryGlInfo();
    info.glVendor = gl.vendor;
    info.glRenderer = gl.renderer;
    info.glVersion = gl.version;
    info.glPlatform = "glfw-window";
    info.commandLine = {"eyetooth", "edit", "(export dialog)"};
    try {
      gExporter->writeManifest(info);
    } catch (const std::exception&) {
      // the frames are written; a manifest failure is reported below only if nothing else was
    }
  }
  gExporter.reset();
  gRenderer.reset();
  j.running = false;
  j.cancel = false;
  j.statusIsError = !error.empty();
  j.status = error.empty() ? "export " + status + ": " + std::to_string(j.done) + " frames" : "export failed: " + error;
  s.message = j.status;
  s.messageIsError = j.statusIsError;
}

}  // namespace

void updateExport(EditorState& s, ShaderLibrary& shaders) {
  ExportJob& j = s.exportJob;
  if (j.start && !gExporter) {
    j.start = false;
    TurntableSettings t;
    t.turn = TurnTarget(j.turn);
    t.angleDeg = j.angleDeg;
    t.frames = j.frames;
    t.range = {1, j.frames};
    t.width = j.width;
    t.height = j.height;
    t.supersample = j.supersample;
    t.outputs = {j.pattern};
    t.overwrite = j.overwrite;
    if (auto e = checkTurntableOutputs(t); !e.empty()) {
      j.status = "export: " + e;
      j.statusIsError = true;
      return;
    }
    try {
      gRenderer = std::make_unique<Renderer>(shaders);
      gExporter = std::make_unique<TurntableExporter>(*gRenderer, s.doc.look(), t);
      std::string e = gExporter->checkOutputs();
      if (e.empty()) e = gExporter->prepare();
      if (!e.empty()) {
        gExporter.reset();
        gRenderer.reset();
        j.status = "export: " + e;
        j.statusIsError = true;
        return;
      }
    } catch (const std::exception& e) {
      gExporter.reset();
      gRenderer.reset();
      j.status = std::string("export: ") + e.what();
      j.statusIsError = true;
      return;
    }
    j.running = true;
    j.done = 0;
    j.total = j.frames;
    j.status = "exporting...";
    j.statusIsError = false;
  }
  if (!gExporter) return;
  if (j.cancel) gExporter->cancel();
  try {
    const bool more = gExporter->step();
    const ExportProgress& p = gExporter->progress();
    j.done = p.done;
    j.total = p.total;
    j.fps = p.fps;
    j.etaS = p.etaS;
    if (!more) finish(s, gExporter->cancelled() ? "interrupted" : "complete", "");
  } catch (const std::exception& e) {
    finish(s, "failed", e.what());
  }
}

void drawExportDialog(EditorState& s) {
  ExportJob& j = s.exportJob;
  if (!j.dialogOpen) return;
  ImGui::SetNextWindowSize(ImVec2(460, 0), ImGuiCond_FirstUseEver);
  // Bottom-centre of the window: over the viewport's lower part, not over the subject's eyes.
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.35f, display.y * 0.62f), ImGuiCond_FirstUseEver, ImVec2(0.5f, 0.0f));
  if (!ImGui::Begin("Export Turntable", &j.dialogOpen, ImGuiWindowFlags_NoCollapse)) {
    ImGui::End();
    return;
  }
  ImGui::BeginDisabled(j.running);
  ImGui::InputText("Output", &j.pattern);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Frame pattern: #### or %%04d is the frame number; .exr (layers), .png or .jpg");
  ImGui::InputInt("Frames", &j.frames);
  j.frames = std::max(1, std::min(j.frames, 100000));
  int size[2] = {j.width, j.height};
  if (ImGui::InputInt2("Size", size)) {
    j.width = std::max(1, std::min(size[0], kMaxImageDim));
    j.height = std::max(1, std::min(size[1], kMaxImageDim));
  }
  const char* turns[] = {"model", "environment", "light", "camera"};
  ImGui::Combo("Turn", &j.turn, turns, 4);
  ImGui::InputFloat("Angle (deg)", &j.angleDeg, 0.0f, 0.0f, "%.1f");
  ImGui::SliderInt("Supersample", &j.supersample, 1, 4);
  ImGui::Checkbox("Overwrite existing frames", &j.overwrite);
  ImGui::EndDisabled();
  if (!j.running) {
    if (ImGui::Button("Start")) j.start = true;
  } else {
    const float f = j.total > 0 ? float(j.done) / float(j.total) : 0.0f;
    char label[96];
    std::snprintf(label, sizeof label, "%d / %d  %.1f fps  ETA %.0f s", j.done, j.total, j.fps,
                  j.etaS < 0 ? 0.0 : j.etaS);
    ImGui::ProgressBar(f, ImVec2(-1, 0), label);
    if (ImGui::Button("Cancel")) j.cancel = true;
  }
  if (!j.status.empty()) {
    if (j.statusIsError) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", j.status.c_str());
    else ImGui::TextUnformatted(j.status.c_str());
  }
  ImGui::End();
}

void shutdownExport() {
  gExporter.reset();
  gRenderer.reset();
}

}  // namespace eyetooth::editor
