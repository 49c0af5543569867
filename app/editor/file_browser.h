// A small ImGui file browser (Debian has no file-dialog library): one modal
// for open, save-as and "pick a file for this parameter". The listing is a
// plain function so a CPU test covers it.
#pragma once
#include <string>
#include <vector>

namespace eyetooth::editor {

struct DirEntry {
  std::string name;  // file or directory name, no path
  bool isDir = false;
};

// Directories first, then files whose extension is in `exts` (".json",
// case-insensitive; empty: every file); each part sorted by name; hidden
// entries skipped. On error returns {} and sets `error`.
std::vector<DirEntry> listDirectory(const std::string& dir, const std::vector<std::string>& exts,
                                    std::string& error);
// True when `path` ends with one of `exts` (case-insensitive).
bool hasExtension(const std::string& path, const std::vector<std::string>& exts);

enum class BrowseFor { OpenPreset, SavePresetAs, LoadB, ParamPath, ScreenshotAs, PartTexture };

struct FileBrowser {
  bool requestOpen = false;  // set by openFileBrowser; the modal opens next frame
  BrowseFor purpose = BrowseFor::OpenPreset;
  std::string title, dir, fileName, error;
  std::vector<std::string> exts;
  std::vector<DirEntry> entries;
  bool saving = false;   // a name may be typed that does not exist yet
  int param = -1;        // ParamPath: the parameter (int(P)) being browsed for
  std::string part, slot;  // PartTexture: the part and texture slot being browsed for
  int selected = -1;
};

void openFileBrowser(FileBrowser& b, BrowseFor purpose, const std::string& title, const std::string& startDir,
                     const std::vector<std::string>& exts, const std::string& fileName = "", bool saving = false);
// Draws the modal; returns true once with the chosen absolute path in `picked`.
bool drawFileBrowser(FileBrowser& b, std::string& picked);

}  // namespace eyetooth::editor
