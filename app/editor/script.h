// Action scripts (`eyetooth edit --script FILE`): one action per line, run one
// per frame through the same functions as the menus and widgets, so undo,
// save and screenshots behave exactly as for a person. Format: docs/EDITOR.md.
#pragma once
#include <string>
#include <vector>

namespace eyetooth::editor {

struct EditorState;

struct ScriptAction {
  int line = 0;
  std::string verb;
  std::vector<std::string> args;  // whitespace-separated words after the verb
  std::string rest;               // everything after the verb, trimmed
};

// Parses the whole script up front; returns "" or "FILE:LINE: message" for the
// first bad line (unknown action, wrong number of arguments).
std::string parseScript(const std::string& text, const std::string& file, std::vector<ScriptAction>& out);

enum class ScriptStep { Next, Quit, Failed, Again };  // Again: run the same action next frame

// Runs one action. `waitFrames` is set by `wait N`; `error` on Failed.
ScriptStep runScriptAction(EditorState& s, const ScriptAction& a, int& waitFrames, std::string& error);

}  // namespace eyetooth::editor
