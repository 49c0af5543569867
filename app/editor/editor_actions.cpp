#include "app/editor/editor_actions.h"

#include <cstdio>
#include <ctime>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "app/editor/scene_actions.h"
#include "render/core/preset.h"

namespace fs = std::filesystem;

namespace eyetooth::editor {

namespace {
const std::vector<std::string> kPresetExts = {".json"};
const std::vector<std::string> kOpenExts = {".json", ".obj", ".gltf", ".glb"};
const std::vector<std::string> kImageExts = {".exr", ".hdr", ".png", ".jpg", ".jpeg"};

std::string startDir(const EditorState& s) {
  if (!s.doc.path().empty()) return fs::path(s.doc.path()).parent_path().string();
  if (!s.settings.lastDir.empty()) return s.settings.lastDir;
  if (!s.sourceDir.empty()) return s.sourceDir + "/presets";
  return ".";
}

void runPending(EditorState& s) {
  const PendingAction p = s.pending;
  s.pending = {};
  switch (p.kind) {
    case PendingAction::Open: openPreset(s, p.path); break;
    case PendingAction::New:
      s.doc.reset();
      showMessage(s, "new look (defaults)");
      break;
    case PendingAction::Quit: s.quit = true; break;
    case PendingAction::None: break;
  }
}

void request(EditorState& s, PendingAction a) {
  s.pending = a;
  if (s.doc.dirty()) s.confirmRequested = true;
  else runPending(s);
}
}  // namespace

void showMessage(EditorState& s, const std::string& text, bool error) {
  s.message = text;
  s.messageIsError = error;
  std::fprintf(error ? stderr : stdout, "%s%s\n", error ? "eyetooth: edit: " : "", text.c_str());
}

void showError(EditorState& s, const std::string& title, const std::string& text) {
  s.errorTitle = title;
  s.errorText = text;
  const auto nl = text.find('\n');
  s.message = title + ": " + (nl == std::string::npos ? text : text.substr(0, nl) + " ...");
  s.messageIsError = true;
  std::fprintf(stderr, "eyetooth: edit: %s:\n", title.c_str());
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) std::fprintf(stderr, "  %s\n", line.c_str());
}

bool openPreset(EditorState& s, const std::string& path) {
  Document before = s.doc;
  try {
    s.doc.open(path);
  } catch (const std::exception& e) {
    showError(s, "Cannot open preset", e.what());
    return false;
  }
  // If its scene cannot be built, the viewport puts this document back (sceneFailed).
  s.scene.fallback = std::move(before);
  s.scene.opening = path;
  s.scene.selected.clear();
  s.scene.isolated.clear();
  s.settings.lastDir = fs::path(path).parent_path().string();
  showMessage(s, "opened " + path);
  return true;
}

void requestOpen(EditorState& s, const std::string& path) { request(s, {PendingAction::Open, path}); }
void requestNew(EditorState& s) { request(s, {PendingAction::New, ""}); }
void requestQuit(EditorState& s) { request(s, {PendingAction::Quit, ""}); }
void cancelPending(EditorState& s) { s.pending = {}; }
bool promptPending(const EditorState& s) { return s.pending.kind != PendingAction::None; }

void answerPrompt(EditorState& s, PromptAnswer a) {
  switch (a) {
    case PromptAnswer::Save: savePreset(s); break;
    case PromptAnswer::Discard: runPending(s); break;
    case PromptAnswer::Cancel: cancelPending(s); break;
  }
}

bool savePreset(EditorState& s, const std::string& path) {
  if (path.empty() && s.doc.path().empty()) {
    saveAs(s);
    return false;
  }
  try {
    s.doc.save(path);
  } catch (const std::exception& e) {
    showError(s, "Cannot save preset", e.what());
    return false;
  }
  showMessage(s, "saved " + s.doc.path());
  // "Save" in the unsaved-changes prompt continues with what was pending.
  if (s.pending.kind != PendingAction::None) runPending(s);
  return true;
}

void saveAs(EditorState& s) {
  const std::string name = s.doc.path().empty() ? "look.json" : fs::path(s.doc.path()).filename().string();
  openFileBrowser(s.browser, BrowseFor::SavePresetAs, "Save Preset As", startDir(s), kPresetExts, name, true);
}

void browseOpen(EditorState& s) {
  openFileBrowser(s.browser, BrowseFor::OpenPreset, "Open Preset or Mesh", startDir(s), kOpenExts);
}

void openFile(EditorState& s, const std::string& path) {
  if (isMeshFile(path)) openMesh(s, path);
  else requestOpen(s, path);
}

void requestScreenshot(EditorState& s, const std::string& path) {
  if (!path.empty()) {
    s.screenshotPath = path;
    return;
  }
  char stamp[32];
  const std::time_t t = std::time(nullptr);
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&t));
  const std::string stem = s.doc.path().empty() ? "untitled" : fs::path(s.doc.path()).stem().string();
  s.screenshotPath = "eyetooth-" + stem + "-" + stamp + ".png";
}

void snapshotB(EditorState& s) {
  s.compare.hasB = true;
  s.compare.bSource = BSource::Look;
  s.compare.b = s.doc.look();
  s.compare.bLabel = "snapshot";
  if (s.compare.mode == ViewMode::A) s.compare.mode = ViewMode::Split;
  showMessage(s, "B = snapshot of the current look");
}

bool loadB(EditorState& s, const std::string& path) {
  Look b;
  try {
    loadPresetFile(path, b);
  } catch (const std::exception& e) {
    showError(s, "Cannot load B", e.what());
    return false;
  }
  s.compare.hasB = true;
  s.compare.bSource = BSource::Look;
  s.compare.b = b;
  s.compare.bLabel = fs::path(path).filename().string();
  if (s.compare.mode == ViewMode::A) s.compare.mode = ViewMode::Split;
  showMessage(s, "B = " + path);
  return true;
}

int findEnvPathParam() {
  const auto& t = paramTable();
  for (int i = 0; i < int(t.size()); ++i)
    if (t[i].type == ParamType::Path && t[i].name.find("env") != std::string::npos) return i;
  return -1;
}

void dropFiles(EditorState& s, const std::vector<std::string>& paths) {
  for (const std::string& p : paths) {
    if (hasExtension(p, kPresetExts)) {
      requestOpen(s, p);
      return;  // one look at a time
    }
    if (isMeshFile(p)) {
      openMesh(s, p);
      return;
    }
    if (hasExtension(p, kImageExts) && !s.hoveredSlot.empty()) {
      setPartTexture(s, s.hoveredSlotPart, s.hoveredSlot, p);
      showMessage(s, "parts." + s.hoveredSlotPart + ".textures." + s.hoveredSlot + " = " + p);
      continue;
    }
    if (hasExtension(p, kImageExts)) {
      const int target = s.hoveredPathParam >= 0 ? s.hoveredPathParam : findEnvPathParam();
      if (target < 0) {
        showMessage(s, "dropped " + fs::path(p).filename().string() +
                           ": this build has no environment-map parameter to take an image", true);
        continue;
      }
      ParamValue v = s.doc.look()[P(target)];
      v.path = p;
      // The same check as preset validation and the loader: a PNG never becomes env.path.
      if (auto e = validateParamValue(P(target), v); !e.empty()) {
        showMessage(s, "dropped " + fs::path(p).filename().string() + ": " + paramTable()[target].name + ": " + e +
                           " (drop a texture onto a part's texture slot)", true);
        continue;
      }
      s.doc.applyEdit(P(target), v);
      showMessage(s, paramTable()[target].name + " = " + p);
      continue;
    }
    showMessage(s, "dropped " + p + ": not a preset (.json), a mesh (.obj .gltf .glb) or an image (.exr .hdr .png .jpg)",
                true);
  }
}

std::vector<std::string> presetDirectories(const EditorState& s) {
  std::vector<std::string> dirs;
  auto add = [&](const fs::path& d) {
    std::error_code ec;
    if (d.empty() || !fs::is_directory(d, ec)) return;
    const std::string c = fs::weakly_canonical(d, ec).string();
    for (const auto& x : dirs)
      if (x == c) return;
    dirs.push_back(c);
  };
  if (!s.sourceDir.empty()) add(fs::path(s.sourceDir) / "presets");
  if (!s.doc.path().empty()) add(fs::absolute(s.doc.path()).parent_path());
  return dirs;
}

}  // namespace eyetooth::editor
