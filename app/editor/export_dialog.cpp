#include "app/editor/export_dialog.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <future>
#include <memory>

#include "app/editor/editor_state.h"
#include "app/export/mp4_encoder.h"
#include "app/export/turntable_exporter.h"
#include "render/core/image.h"
#include "render/gl/gl_context.h"
#include "render/gl/renderer.h"

namespace fs = std::filesystem;

namespace eyetooth::editor {

const std::vector<std::string>& exportCompressions() {
  static const std::vector<std::string> kNames = {"zip", "piz", "dwaa", "dwab", "zips", "rle", "pxr24", "b44", "b44a", "none"};
  return kNames;
}

namespace {

// One export at a time; its own Renderer so the viewport keeps its targets.
std::unique_ptr<Renderer> gRenderer;
std::unique_ptr<TurntableExporter> gExporter;
std::future<std::string> gMp4;  // ffmpeg in the background: "" or the error

// The dialog's fields as `eyetooth turntable` settings (the same defaults).
TurntableSettings settingsFor(const ExportJob& j) {
  TurntableSettings t;
  t.turn = TurnTarget(j.turn);
  t.angleDeg = j.angleDeg;
  t.frames = j.frames;
  t.range = {1, j.frames};
  t.width = j.width;
  t.height = j.height;
  t.supersample = j.supersample;
  t.outputs = {j.pattern};
  if (!j.pattern2.empty()) t.outputs.push_back(j.pattern2);
  t.transparent = j.transparent;
  t.aovs = j.aovLayers ? "all" : "none";
  t.cryptomatte = j.cryptomatte && j.aovLayers;
  t.compression = exportCompressions().at(size_t(std::clamp(j.compression, 0, int(exportCompressions().size()) - 1)));
  t.pupil = j.pupil == 1 ? PupilMode::Animate : PupilMode::Settle;
  t.fps = j.fps;
  t.overwrite = j.overwrite;
  t.resume = j.resume;
  return t;
}

// The PNG/JPEG pattern ffmpeg encodes, or nullptr.
const std::string* displayPattern(const ExportJob& j) {
  for (const std::string* p : {&j.pattern, &j.pattern2}) {
    FramePattern fp;
    if (!p->empty() && fp.parse(*p).empty() && isDisplayKind(imageFileKindFor(fp.expand(1)))) return p;
  }
  return nullptr;
}

// "" or why the MP4 cannot be made (checked before the frames are rendered, as the CLI does).
std::string checkMp4(const ExportJob& j) {
  if (j.mp4.empty()) return "";
  if (fs::path(j.mp4).extension() != ".mp4") return "MP4 '" + j.mp4 + "': the file name must end in .mp4";
  if (!displayPattern(j)) return "the MP4 is made from .png or .jpg frames: give a PNG or JPEG output";
  if (findFfmpeg().empty()) return "the MP4 needs ffmpeg on PATH (apt install ffmpeg)";
  return makeOutputFolder(j.mp4);  // made, as the frames' folders are
}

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
  j.overwrite = j.resume = false;  // an answer holds for one start
  j.statusIsError = !error.empty();
  j.status = error.empty() ? "export " + status + ": " + std::to_string(j.done) + " frames" : "export failed: " + error;
  if (error.empty() && status == "complete" && !j.mp4.empty()) {
    // ffmpeg runs beside the UI: the window stays live while the movie encodes.
    FramePattern p;
    p.parse(*displayPattern(j));
    const std::string ffmpeg = findFfmpeg(), mp4 = j.mp4;
    const FrameRange range{1, j.frames};
    const double fps = j.fps;
    gMp4 = std::async(std::launch::async, [=]() -> std::string {
      try {
        encodeMp4(ffmpeg, p, range, fps, mp4);
        return "";
      } catch (const std::exception& e) {
        return e.what();
      }
    });
    j.encoding = true;
    j.status += "; encoding " + mp4 + "...";
  }
  s.message = j.status;
  s.messageIsError = j.statusIsError;
}

}  // namespace

void updateExport(EditorState& s, ShaderLibrary& shaders) {
  ExportJob& j = s.exportJob;
  if (j.encoding && gMp4.valid() && gMp4.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
    const std::string e = gMp4.get();
    j.encoding = false;
    j.statusIsError = !e.empty();
    j.status = e.empty() ? "export complete: " + std::to_string(j.done) + " frames and " + j.mp4 : "MP4 failed: " + e;
    s.message = j.status;
    s.messageIsError = j.statusIsError;
  }
  if (j.start && !gExporter && !j.encoding) {
    j.start = false;
    j.existing.clear();
    const TurntableSettings t = settingsFor(j);
    auto refuse = [&](const std::string& e) {
      j.status = "export: " + e;
      j.statusIsError = true;
      j.overwrite = j.resume = false;
    };
    if (auto e = checkMp4(j); !e.empty()) return refuse(e);
    // Never replace files without asking: find the first one that exists and put the question.
    if (!j.overwrite && !j.resume) {
      std::vector<std::string> names;
      for (const std::string& o : t.outputs) {
        FramePattern p;
        if (!p.parse(o).empty()) continue;
        for (int f = 1; f <= t.frames && names.size() < 1; ++f)
          if (std::error_code ec; fs::exists(p.expand(f), ec)) names.push_back(p.expand(f));
      }
      if (std::error_code ec; names.empty() && !j.mp4.empty() && fs::exists(j.mp4, ec)) names.push_back(j.mp4);
      if (!names.empty()) {
        j.existing = names[0];
        j.status = "'" + names[0] + "' exists: overwrite, resume (keep complete frames) or cancel";
        j.statusIsError = false;
        return;
      }
    }
    if (auto e = checkTurntableOutputs(t); !e.empty()) return refuse(e);
    try {
      gRenderer = std::make_unique<Renderer>(shaders);
      gExporter = std::make_unique<TurntableExporter>(*gRenderer, s.doc.look(), t);
      std::string e = gExporter->checkOutputs();
      if (e.empty()) e = gExporter->prepare();
      if (!e.empty()) {
        gExporter.reset();
        gRenderer.reset();
        return refuse(e);
      }
    } catch (const std::exception& e) {
      gExporter.reset();
      gRenderer.reset();
      return refuse(e.what());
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
    j.rate = p.fps;
    j.etaS = p.etaS;
    if (!more) finish(s, gExporter->cancelled() ? "interrupted" : "complete", "");
  } catch (const std::exception& e) {
    finish(s, "failed", e.what());
  }
}

void answerExportQuestion(EditorState& s, ExportAnswer a) {
  ExportJob& j = s.exportJob;
  if (j.existing.empty()) return;
  j.existing.clear();
  j.status.clear();
  if (a == ExportAnswer::Cancel) return;
  j.overwrite = a == ExportAnswer::Overwrite;
  j.resume = a == ExportAnswer::Resume;
  j.start = true;
}

void drawExportDialog(EditorState& s) {
  ExportJob& j = s.exportJob;
  if (!j.dialogOpen) return;
  ImGui::SetNextWindowSize(ImVec2(480, 0), ImGuiCond_FirstUseEver);
  // Bottom-centre of the window: over the viewport's lower part, not over the subject's eyes.
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.35f, display.y * 0.55f), ImGuiCond_FirstUseEver, ImVec2(0.5f, 0.0f));
  if (!ImGui::Begin("Export Turntable", &j.dialogOpen, ImGuiWindowFlags_NoCollapse)) {
    ImGui::End();
    return;
  }
  const bool busy = j.running || j.encoding || !j.existing.empty();
  ImGui::BeginDisabled(busy);
  ImGui::InputText("Output", &j.pattern);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Frame pattern: #### or %%04d is the frame number; .png/.jpg (tone-mapped) or .exr (layers)");
  ImGui::InputTextWithHint("Second output", "optional, e.g. out/turntable_####.exr", &j.pattern2);
  ImGui::InputInt("Frames", &j.frames);
  j.frames = std::max(1, std::min(j.frames, kMaxFrameNumber));
  int size[2] = {j.width, j.height};
  if (ImGui::InputInt2("Size", size)) {
    j.width = std::max(1, std::min(size[0], kMaxImageDim));
    j.height = std::max(1, std::min(size[1], kMaxImageDim));
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("View > Resolution gate shows this frame in the viewport");
  const char* turns[] = {"model", "environment", "light", "camera"};
  ImGui::Combo("Turn", &j.turn, turns, 4);
  ImGui::InputFloat("Angle (deg)", &j.angleDeg, 0.0f, 0.0f, "%g");
  ImGui::SliderInt("Supersample", &j.supersample, 1, 4);
  ImGui::Checkbox("Transparent", &j.transparent);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Black background with alpha 0 (EXR and PNG); alpha = coverage");
  ImGui::SameLine();
  ImGui::Checkbox("AOV layers in EXR", &j.aovLayers);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("diffuse, specular, ao, normal, depth, material beside the beauty");
  ImGui::SameLine();
  ImGui::BeginDisabled(!j.aovLayers);
  ImGui::Checkbox("Cryptomatte", &j.cryptomatte);
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("CryptoMaterial mattes in the EXR (antialiased with supersampling)");
  std::vector<const char*> comp;
  for (auto& c : exportCompressions()) comp.push_back(c.c_str());
  ImGui::Combo("EXR compression", &j.compression, comp.data(), int(comp.size()));
  if (const std::string w = lossyDataWarning(settingsFor(j)); !w.empty())
  {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.8f, 0.4f, 1.0f));
    ImGui::TextWrapped("%s", w.c_str());
    ImGui::PopStyleColor();
  }
  const char* pupils[] = {"settle", "animate"};
  ImGui::Combo("Pupil", &j.pupil, pupils, 2);
  ImGui::InputFloat("FPS", &j.fps, 0.0f, 0.0f, "%g");
  j.fps = std::clamp(j.fps, 1.0f, 240.0f);
  ImGui::InputTextWithHint("MP4", "optional, e.g. out/turntable.mp4", &j.mp4);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("H.264, Rec.709 tagged, from the PNG/JPEG frames (needs ffmpeg)");
  ImGui::EndDisabled();
  if (!j.existing.empty()) {
    ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.4f, 1.0f), "'%s' already exists.", j.existing.c_str());
    if (ImGui::Button("Overwrite")) answerExportQuestion(s, ExportAnswer::Overwrite);
    ImGui::SameLine();
    if (ImGui::Button("Resume")) answerExportQuestion(s, ExportAnswer::Resume);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Keep the frames that are complete, render the rest");
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) answerExportQuestion(s, ExportAnswer::Cancel);
  } else if (j.running) {
    const float f = j.total > 0 ? float(j.done) / float(j.total) : 0.0f;
    char label[96];
    std::snprintf(label, sizeof label, "%d / %d  %.1f fps  ETA %.0f s", j.done, j.total, j.rate,
                  j.etaS < 0 ? 0.0 : j.etaS);
    ImGui::ProgressBar(f, ImVec2(-1, 0), label);
    if (ImGui::Button("Cancel")) j.cancel = true;
  } else if (!j.encoding) {
    if (ImGui::Button("Start")) j.start = true;
  }
  if (!j.status.empty() && j.existing.empty()) {
    if (j.statusIsError) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", j.status.c_str());
    else ImGui::TextUnformatted(j.status.c_str());
  }
  ImGui::End();
}

void shutdownExport() {
  gExporter.reset();
  gRenderer.reset();
  if (gMp4.valid()) gMp4.wait();  // the movie's temporary is committed or removed, never left half
}

}  // namespace eyetooth::editor
