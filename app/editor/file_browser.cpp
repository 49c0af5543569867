#include "app/editor/file_browser.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace fs = std::filesystem;

namespace eyetooth::editor {

namespace {
std::string lower(std::string s) {
  for (auto& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

void refresh(FileBrowser& b) {
  b.entries = listDirectory(b.dir, b.exts, b.error);
  b.selected = -1;
}
}  // namespace

bool hasExtension(const std::string& path, const std::vector<std::string>& exts) {
  const std::string ext = lower(fs::path(path).extension().string());
  for (const auto& e : exts)
    if (ext == lower(e)) return true;
  return false;
}

std::vector<DirEntry> listDirectory(const std::string& dir, const std::vector<std::string>& exts,
                                    std::string& error) {
  error.clear();
  std::vector<DirEntry> dirs, files;
  std::error_code ec;
  fs::directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec);
  if (ec) {
    error = "cannot list " + dir + ": " + ec.message();
    return {};
  }
  for (const auto& e : it) {
    const std::string name = e.path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    std::error_code ec2;
    if (e.is_directory(ec2)) dirs.push_back({name, true});
    else if (exts.empty() || hasExtension(name, exts)) files.push_back({name, false});
  }
  auto byName = [](const DirEntry& a, const DirEntry& b) { return lower(a.name) < lower(b.name); };
  std::sort(dirs.begin(), dirs.end(), byName);
  std::sort(files.begin(), files.end(), byName);
  dirs.insert(dirs.end(), files.begin(), files.end());
  return dirs;
}

void openFileBrowser(FileBrowser& b, BrowseFor purpose, const std::string& title, const std::string& startDir,
                     const std::vector<std::string>& exts, const std::string& fileName, bool saving) {
  b.requestOpen = true;
  b.purpose = purpose;
  b.title = title;
  std::error_code ec;
  b.dir = fs::is_directory(startDir, ec) ? fs::absolute(startDir, ec).lexically_normal().string()
                                         : fs::current_path(ec).string();
  b.exts = exts;
  b.fileName = fileName;
  b.saving = saving;
  refresh(b);
}

bool drawFileBrowser(FileBrowser& b, std::string& picked) {
  const std::string popupId = b.title + "###file-browser";
  if (b.requestOpen) {
    ImGui::OpenPopup(popupId.c_str());
    b.requestOpen = false;
  }
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowSize(ImVec2(std::min(720.0f, display.x * 0.9f), std::min(520.0f, display.y * 0.85f)),
                           ImGuiCond_Appearing);
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (!ImGui::BeginPopupModal(popupId.c_str(), nullptr, ImGuiWindowFlags_NoSavedSettings)) return false;

  bool done = false;
  auto choose = [&](const fs::path& p) {
    picked = p.lexically_normal().string();
    done = true;
  };

  if (ImGui::Button("Up")) {
    b.dir = fs::path(b.dir).parent_path().string();
    refresh(b);
  }
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1.0f);
  if (ImGui::InputText("##dir", &b.dir, ImGuiInputTextFlags_EnterReturnsTrue)) refresh(b);

  const float footer = ImGui::GetFrameHeightWithSpacing() * 2.0f + ImGui::GetStyle().ItemSpacing.y;
  if (ImGui::BeginChild("entries", ImVec2(0, -footer), true)) {
    if (!b.error.empty()) ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "%s", b.error.c_str());
    std::string enter;
    for (int i = 0; i < int(b.entries.size()); ++i) {
      const DirEntry& e = b.entries[i];
      const std::string label = e.isDir ? "[dir]  " + e.name : "       " + e.name;
      if (ImGui::Selectable(label.c_str(), b.selected == i, ImGuiSelectableFlags_AllowDoubleClick)) {
        b.selected = i;
        if (!e.isDir) b.fileName = e.name;
        if (ImGui::IsMouseDoubleClicked(0)) {
          if (e.isDir) enter = e.name;
          else choose(fs::path(b.dir) / e.name);
        }
      }
    }
    if (!enter.empty()) {
      b.dir = (fs::path(b.dir) / enter).lexically_normal().string();
      refresh(b);
    }
  }
  ImGui::EndChild();

  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted("File");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1.0f);
  const bool enterPressed = ImGui::InputText("##file", &b.fileName, ImGuiInputTextFlags_EnterReturnsTrue);
  std::string filter;
  for (const auto& e : b.exts) filter += (filter.empty() ? "" : " ") + ("*" + e);
  ImGui::TextDisabled("%s", filter.empty() ? "all files" : filter.c_str());
  ImGui::SameLine(ImGui::GetWindowContentRegionMax().x - 170.0f);
  const bool ok = ImGui::Button(b.saving ? "Save" : "Open", ImVec2(80, 0)) || enterPressed;
  if (ok && !b.fileName.empty()) {
    fs::path p = fs::path(b.fileName).is_absolute() ? fs::path(b.fileName) : fs::path(b.dir) / b.fileName;
    // Save As without an extension gets the first one of the filter.
    if (b.saving && !b.exts.empty() && p.extension().empty()) p += b.exts.front();
    std::error_code ec;
    if (b.saving || fs::is_regular_file(p, ec)) choose(p);
    else b.error = p.string() + " does not exist";
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel", ImVec2(80, 0)) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape)))
    ImGui::CloseCurrentPopup();
  if (done) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
  return done;
}

}  // namespace eyetooth::editor
