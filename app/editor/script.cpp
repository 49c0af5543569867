#include "app/editor/script.h"

#include <imgui.h>

#include <map>
#include <sstream>

#include "app/editor/camera_controls.h"
#include "app/editor/editor_actions.h"
#include "render/core/camera.h"

namespace eyetooth::editor {

namespace {

struct VerbSpec {
  int minArgs, maxArgs;  // -1: any
};

const std::map<std::string, VerbSpec>& verbs() {
  static const std::map<std::string, VerbSpec> v = {
      {"set", {2, -1}},        {"reset", {1, 1}},      {"reset-group", {1, 1}}, {"undo", {0, 0}},
      {"redo", {0, 0}},        {"open", {1, -1}},      {"save", {0, -1}},       {"screenshot", {1, -1}},
      {"snapshot-b", {0, 0}},  {"load-b", {1, -1}},    {"view", {1, 1}},        {"split", {1, 1}},
      {"orbit", {2, 2}},       {"pan", {2, 2}},        {"zoom", {1, 1}},        {"focal", {1, 1}},
      {"drop", {1, -1}},       {"wait", {1, 1}},       {"expect", {2, -1}},     {"expect-dirty", {1, 1}},
      {"expect-undo", {1, 1}}, {"new", {0, 0}},        {"quit", {0, 0}},
      {"window-screenshot", {1, -1}}, {"expect-error", {1, -1}}, {"expect-not", {2, -1}},
      {"close", {0, 0}},       {"answer", {1, 1}},     {"expect-prompt", {1, 1}}, {"filter", {0, -1}},
      {"sleep", {1, 1}},       {"expect-shader-error", {1, -1}},
      {"export", {3, 3}},      {"wait-export", {0, 0}},
      {"drag", {3, 3}},        {"click", {1, 1}},      {"key", {1, 1}},
  };
  return v;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

bool toFloat(const std::string& t, float& out) {
  try {
    size_t n = 0;
    out = std::stof(t, &n);
    return n == t.size();
  } catch (...) {
    return false;
  }
}

// "NAME VALUE..." -> parameter and the value text after the name.
bool paramAndValue(const ScriptAction& a, P& id, std::string& value, std::string& error) {
  const auto p = findParam(a.args[0]);
  if (!p) {
    const std::string hint = suggestParam(a.args[0]);
    error = "unknown parameter '" + a.args[0] + "'" + (hint.empty() ? "" : " (did you mean '" + hint + "'?)");
    return false;
  }
  id = *p;
  value = trim(a.rest.substr(a.args[0].size()));
  return true;
}

}  // namespace

std::string parseScript(const std::string& text, const std::string& file, std::vector<ScriptAction>& out) {
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    line = trim(line.substr(0, line.find('#')));
    if (line.empty()) continue;
    ScriptAction a;
    a.line = n;
    std::istringstream words(line);
    words >> a.verb;
    for (std::string w; words >> w;) a.args.push_back(w);
    a.rest = trim(line.substr(a.verb.size()));
    auto it = verbs().find(a.verb);
    if (it == verbs().end())
      return file + ":" + std::to_string(n) + ": unknown action '" + a.verb + "'";
    const int k = int(a.args.size());
    if (k < it->second.minArgs || (it->second.maxArgs >= 0 && k > it->second.maxArgs))
      return file + ":" + std::to_string(n) + ": wrong number of arguments for '" + a.verb + "'";
    out.push_back(a);
  }
  return "";
}

ScriptStep runScriptAction(EditorState& s, const ScriptAction& a, int& waitFrames, std::string& error) {
  const std::string& v = a.verb;
  auto fail = [&](const std::string& e) {
    error = e;
    return ScriptStep::Failed;
  };
  if (v == "set" || v == "expect" || v == "expect-not") {
    P id;
    std::string text;
    if (!paramAndValue(a, id, text, error)) return ScriptStep::Failed;
    ParamValue value = s.doc.look()[id];
    if (auto e = parseParamValue(id, text, value); !e.empty()) return fail(a.args[0] + ": " + e);
    const bool same = formatParamValue(id, value) == formatParamValue(id, s.doc.look()[id]);
    if (v == "set") {
      s.doc.applyEdit(id, value);
    } else if (v == "expect-not") {
      if (same) return fail("expected " + a.args[0] + " to differ from " + formatParamValue(id, value));
    } else if (formatParamValue(id, value) != formatParamValue(id, s.doc.look()[id])) {
      return fail("expected " + a.args[0] + " = " + formatParamValue(id, value) + ", got " +
                  formatParamValue(id, s.doc.look()[id]));
    }
  } else if (v == "reset") {
    const auto id = findParam(a.args[0]);
    if (!id) return fail("unknown parameter '" + a.args[0] + "'");
    s.doc.resetParam(*id);
  } else if (v == "reset-group") {
    s.doc.resetGroup(a.args[0]);
  } else if (v == "undo") {
    if (!s.doc.undo()) return fail("nothing to undo");
  } else if (v == "redo") {
    if (!s.doc.redo()) return fail("nothing to redo");
  } else if (v == "open") {
    if (!openPreset(s, a.rest)) return fail("cannot open " + a.rest + ": " + s.errorText);
  } else if (v == "save") {
    if (a.rest.empty() && s.doc.path().empty()) return fail("save: the look has no file name yet");
    if (!savePreset(s, a.rest)) return fail(s.errorText);
  } else if (v == "screenshot") {
    requestScreenshot(s, a.rest);
  } else if (v == "window-screenshot") {
    s.windowShotPath = a.rest;
  } else if (v == "snapshot-b") {
    snapshotB(s);
  } else if (v == "load-b") {
    if (!loadB(s, a.rest)) return fail(s.errorText);
  } else if (v == "view") {
    const std::string& m = a.args[0];
    if (m == "a") s.compare.mode = ViewMode::A;
    else if (m == "split") s.compare.mode = ViewMode::Split;
    else if (m == "diff") s.compare.mode = ViewMode::Difference;
    else return fail("view: expected a, split or diff");
    if (m != "a" && !s.compare.hasB) return fail("view " + m + ": no B (snapshot-b or load-b first)");
  } else if (v == "split") {
    float f;
    if (!toFloat(a.args[0], f) || f < 0.0f || f > 1.0f) return fail("split: expected a number in [0, 1]");
    s.compare.split = f;
  } else if (v == "orbit" || v == "pan") {
    float dx, dy;
    if (!toFloat(a.args[0], dx) || !toFloat(a.args[1], dy)) return fail(v + ": expected two numbers (pixels)");
    Look l = s.doc.look();
    if (v == "orbit") orbitCamera(l, dx, dy);
    else panCamera(l, dx, dy, 720.0f);  // as in a 720-pixel-high viewport
    s.doc.applyLook(l);
  } else if (v == "zoom") {
    float steps;
    if (!toFloat(a.args[0], steps)) return fail("zoom: expected a number of wheel steps");
    Look l = s.doc.look();
    zoomCamera(l, steps);
    s.doc.applyLook(l);
  } else if (v == "focal") {
    float mm;
    if (!toFloat(a.args[0], mm) || mm <= 0.0f) return fail("focal: expected millimetres > 0");
    ParamValue fov = s.doc.look()[P::camera_fov];
    fov.v.x = fovFromFocalLength(mm);
    if (auto e = validateParamValue(P::camera_fov, fov); !e.empty()) return fail("focal: camera.fov " + e);
    s.doc.applyEdit(P::camera_fov, fov);
  } else if (v == "drop") {
    dropFiles(s, {a.rest});
  } else if (v == "wait") {
    float n;
    if (!toFloat(a.args[0], n) || n < 0) return fail("wait: expected a number of frames");
    waitFrames = int(n);
  } else if (v == "expect-dirty") {
    const bool want = a.args[0] == "yes";
    if (s.doc.dirty() != want) return fail(std::string("expected the look to be ") + (want ? "dirty" : "saved"));
  } else if (v == "expect-undo") {
    float n;
    if (!toFloat(a.args[0], n)) return fail("expect-undo: expected a number of steps");
    if (int(s.doc.history().undoSteps()) != int(n))
      return fail("expected " + a.args[0] + " undo steps, have " + std::to_string(s.doc.history().undoSteps()));
  } else if (v == "drag" || v == "click") {
    // Real mouse input on a parameter's widget (or "viewport"), through ImGui.
    int target = kTargetViewport;
    if (a.args[0] != "viewport") {
      const auto id = findParam(a.args[0]);
      if (!id) return fail("unknown parameter '" + a.args[0] + "'");
      target = int(*id);
      s.revealParam = target;
    }
    float dx = 0, dy = 0;
    if (v == "drag" && (!toFloat(a.args[1], dx) || !toFloat(a.args[2], dy)))
      return fail("drag: expected TARGET DX DY (pixels)");
    waitFrames = 2;  // let the panel scroll the widget into view before the mouse goes there
    if (v == "drag") queueDrag(s.input, target, dx, dy);
    else queueClick(s.input, target);
  } else if (v == "key") {
    if (auto e = queueKey(s.input, a.args[0]); !e.empty()) return fail(e);
  } else if (v == "close") {
    requestQuit(s);  // the window's close button: asks when there are unsaved changes
  } else if (v == "answer") {
    if (!promptPending(s)) return fail("answer: no unsaved-changes prompt is open");
    const std::string& w = a.args[0];
    if (w == "save") answerPrompt(s, PromptAnswer::Save);
    else if (w == "discard") answerPrompt(s, PromptAnswer::Discard);
    else if (w == "cancel") answerPrompt(s, PromptAnswer::Cancel);
    else return fail("answer: expected save, discard or cancel");
  } else if (v == "expect-prompt") {
    if (promptPending(s) != (a.args[0] == "yes"))
      return fail(std::string("expected ") + (a.args[0] == "yes" ? "an" : "no") + " unsaved-changes prompt");
  } else if (v == "filter") {
    s.paramFilter = a.rest;
  } else if (v == "sleep") {
    float secs;
    if (!toFloat(a.args[0], secs) || secs < 0) return fail("sleep: expected seconds");
    s.scriptResumeTime = ImGui::GetTime() + secs;  // frames go on (hot reload, rendering)
  } else if (v == "expect-shader-error") {
    if (s.shaderError.find(a.rest) == std::string::npos)
      return fail("expected a shader error containing '" + a.rest + "', have '" + s.shaderError + "'");
  } else if (v == "expect-error") {
    if (s.errorText.find(a.rest) == std::string::npos)
      return fail("expected an error containing '" + a.rest + "', have '" + s.errorText + "'");
    s.errorText.clear();  // dismisses the error dialog
  } else if (v == "new") {
    s.doc.reset();
  } else if (v == "export") {  // export PATTERN FRAMES WxH: the dialog's Start with these settings
    ExportJob& j = s.exportJob;
    float frames;
    const auto x = a.args[2].find('x');
    if (!toFloat(a.args[1], frames) || frames < 1 || x == std::string::npos)
      return fail("export: expected PATTERN FRAMES WIDTHxHEIGHT");
    j.pattern = a.args[0];
    j.frames = int(frames);
    j.width = std::atoi(a.args[2].substr(0, x).c_str());
    j.height = std::atoi(a.args[2].substr(x + 1).c_str());
    j.dialogOpen = true;
    j.start = true;
  } else if (v == "wait-export") {
    if (s.exportJob.start || s.exportJob.running) return ScriptStep::Again;
    if (s.exportJob.statusIsError) return fail(s.exportJob.status);
  } else if (v == "quit") {
    return ScriptStep::Quit;
  }
  return ScriptStep::Next;
}

}  // namespace eyetooth::editor
