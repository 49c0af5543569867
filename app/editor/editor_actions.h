// The editor's commands. The menus, shortcuts, drops and the action script
// (script.h) all call these, so a scripted run goes through the same code as
// a person clicking.
#pragma once
#include <string>
#include <vector>

#include "app/editor/editor_state.h"

namespace eyetooth::editor {

// Opens a preset now; on error shows every problem and leaves the look as it was (also
// when its mesh cannot be loaded: the viewport restores the previous document then).
bool openPreset(EditorState& s, const std::string& path);
// Asks about unsaved changes first, then opens / starts a new look / quits.
void requestOpen(EditorState& s, const std::string& path);
void requestNew(EditorState& s);
void requestQuit(EditorState& s);
// The unsaved-changes prompt's buttons. Save continues with the pending
// action once saved (untitled: after Save As); Discard runs it; Cancel drops it.
enum class PromptAnswer { Save, Discard, Cancel };
void answerPrompt(EditorState& s, PromptAnswer a);
bool promptPending(const EditorState& s);  // an action waits for the answer
void cancelPending(EditorState& s);

// Saves (path "" = the current file; untitled opens Save As). False on error.
bool savePreset(EditorState& s, const std::string& path = "");
void saveAs(EditorState& s);
// Browse for a preset or a mesh to open (checks unsaved changes when a preset is picked).
void browseOpen(EditorState& s);
// File > Open's choice: a mesh opens into the current look (app/editor/scene_actions.h),
// a preset after the unsaved-changes prompt.
void openFile(EditorState& s, const std::string& path);

// Screenshot of the viewport (what it shows, A/B included) as PNG; "" picks
// eyetooth-<name>-<time>.png in the working directory.
void requestScreenshot(EditorState& s, const std::string& path = "");

void snapshotB(EditorState& s);
bool loadB(EditorState& s, const std::string& path);

// Dropped files: a .json opens (with the prompt), a mesh opens into the look, an image
// sets the texture slot or Path parameter under the mouse, else the first Path
// parameter named "*env*".
void dropFiles(EditorState& s, const std::vector<std::string>& paths);

// The first Path parameter whose name contains "env", or -1.
int findEnvPathParam();

void showMessage(EditorState& s, const std::string& text, bool error = false);
void showError(EditorState& s, const std::string& title, const std::string& text);

// Directories the preset browser lists: presets/ of the source tree and the
// current preset's directory (deduplicated, existing only).
std::vector<std::string> presetDirectories(const EditorState& s);

}  // namespace eyetooth::editor
