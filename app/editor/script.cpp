#include "app/editor/script.h"

#include "app/editor/export_dialog.h"

#include <imgui.h>

#include <cmath>
#include <map>
#include <sstream>

#include "app/cli_args.h"
#include "app/editor/camera_controls.h"
#include "app/editor/editor_actions.h"
#include "app/editor/reference_view.h"
#include "app/editor/scene_actions.h"
#include "app/export/frame_pattern.h"
#include "render/core/camera.h"
#include "render/core/preset.h"
#include "render/gl/renderer.h"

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
      {"export", {3, -1}},     {"wait-export", {0, 0}}, {"export-answer", {1, 1}}, {"expect-export-question", {1, 1}},
      {"gate", {1, 1}}, {"bake", {1, -1}}, {"wait-bake", {0, 0}}, {"wait-scene", {0, 0}},
      {"cancel-bake", {0, 0}}, {"mark", {1, 1}},
      {"drag", {3, 3}},        {"click", {1, 2}},      {"key", {1, 1}},
      {"part-model", {2, 2}},  {"part-visible", {2, 2}}, {"isolate", {1, 1}},  {"part-texture", {2, -1}},
      {"select", {1, 1}},      {"expect-selected", {1, 1}}, {"pick-mode", {1, 1}},
      {"blendshape", {2, 2}},  {"reset-blendshapes", {0, 0}}, {"blendshape-filter", {0, -1}}, {"frame", {1, 1}},
      {"expect-part", {2, 3}}, {"expect-message", {1, -1}}, {"expect-scene", {1, -1}}, {"expect-warning", {1, -1}},
      {"reference", {1, 1}},   {"reference-brdf", {1, 1}}, {"reference-spp", {1, 1}}, {"reference-scale", {1, 1}},
      {"wait-reference", {1, 1}}, {"expect-reference-below", {1, 1}}, {"expect-reference-runs", {1, 1}},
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

// The part named `name` in the scene the viewport last built, or an error.
bool scenePart(const EditorState& s, const std::string& name, const ScenePart*& out, std::string& error) {
  if (!s.scene.built) {
    error = "no scene has been built yet";
    return false;
  }
  const int k = findPart(s.scene, name);
  if (k < 0) {
    std::vector<std::string> names;
    for (const auto& p : s.scene.parts.parts) names.push_back(p.name);
    const std::string hint = suggestName(name, names);
    error = "the scene has no part '" + name + "'" + (hint.empty() ? "" : " (did you mean '" + hint + "'?)");
    return false;
  }
  out = &s.scene.parts.parts[size_t(k)];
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
  if (v == "set" && (a.args[0].rfind("blendshapes.", 0) == 0 || a.args[0].rfind("parts.", 0) == 0)) {
    Look l = s.doc.look();  // the preset's "blendshapes" / "parts", as --set takes them
    if (auto e = applyOverride(a.args[0] + "=" + trim(a.rest.substr(a.args[0].size())), l); !e.empty()) return fail(e);
    s.doc.applyLook(l);
  } else if (v == "set" || v == "expect" || v == "expect-not") {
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
    if (isMeshFile(a.rest)) openMesh(s, a.rest);  // loaded before the next action; a failure shows in the status line
    else if (!openPreset(s, a.rest)) return fail("cannot open " + a.rest + ": " + s.errorText);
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
    if (v == "click" && a.args.size() == 2 && a.args[1] != "alt") return fail("click: expected TARGET [alt]");
    waitFrames = 2;  // let the panel scroll the widget into view before the mouse goes there
    if (v == "drag") queueDrag(s.input, target, dx, dy);
    else queueClick(s.input, target, a.args.size() == 2);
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
  } else if (v == "mark") {  // mark NAME: the following frames' times count under NAME (--frame-log)
    s.frameLog.mark(a.args[0]);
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
  } else if (v == "export") {
    // export PATTERN FRAMES WxH [out2=P] [mp4=F] [transparent=0|1] [aovs=0|1] [fps=N] [compression=NAME]:
    // the dialog's Start with these settings
    ExportJob& j = s.exportJob;
    int frames = 0, w = 0, h = 0;  // checked, never cast: "1e20" frames or a 10-digit width is refused
    if (!cli::parseInteger("frames", a.args[1], 1, kMaxFrameNumber, frames).empty() ||
        !cli::parseSize(a.args[2], kMaxImageDim, w, h).empty())
      return fail("export: expected PATTERN FRAMES WIDTHxHEIGHT [key=value...]");
    j.pattern = a.args[0];
    j.frames = frames;
    j.width = w;
    j.height = h;
    for (size_t k = 3; k < a.args.size(); ++k) {
      const std::string& kv = a.args[k];
      const auto eq = kv.find('=');
      const std::string key = kv.substr(0, eq), value = eq == std::string::npos ? "" : kv.substr(eq + 1);
      double f = 0;
      if (key == "out2") j.pattern2 = value;
      else if (key == "mp4") j.mp4 = value;
      else if ((key == "transparent" || key == "aovs" || key == "cryptomatte") && (value == "0" || value == "1"))
        (key == "transparent" ? j.transparent : key == "aovs" ? j.aovLayers : j.cryptomatte) = value == "1";
      else if (key == "fps" && cli::parseReal("fps", value, 1.0, 240.0, f).empty()) j.fps = float(f);
      else if (key == "compression") {
        const auto& c = exportCompressions();
        const auto it = std::find(c.begin(), c.end(), value);
        if (it == c.end()) return fail("export: unknown compression '" + value + "'");
        j.compression = int(it - c.begin());
      } else {
        return fail("export: bad setting '" + kv + "' (out2=P, mp4=F, transparent=0|1, aovs=0|1, cryptomatte=0|1, fps=1..240, compression=NAME)");
      }
    }
    j.dialogOpen = true;
    j.start = true;
  } else if (v == "export-answer") {
    if (s.exportJob.existing.empty()) return fail("export-answer: no question is open");
    const std::string& w = a.args[0];
    if (w == "overwrite") answerExportQuestion(s, ExportAnswer::Overwrite);
    else if (w == "resume") answerExportQuestion(s, ExportAnswer::Resume);
    else if (w == "cancel") answerExportQuestion(s, ExportAnswer::Cancel);
    else return fail("export-answer: expected overwrite, resume or cancel");
  } else if (v == "expect-export-question") {
    if (s.exportJob.start) return ScriptStep::Again;  // the Start is handled on the next frame
    if (s.exportJob.existing.empty() == (a.args[0] == "yes"))
      return fail(std::string("expected ") + (a.args[0] == "yes" ? "a" : "no") + " question about existing files (" +
                  s.exportJob.status + ")");
  } else if (v == "gate") {
    if (a.args[0] != "on" && a.args[0] != "off") return fail("gate: expected on or off");
    s.resolutionGate = a.args[0] == "on";
  } else if (v == "bake") {  // bake PART|MODEL...: the Parts panel's Bake button for these parts
    if (s.bakeJob.running) return fail("a bake is already running");
    s.bakeJob.parts = a.args;
    s.bakeJob.start = true;
  } else if (v == "cancel-bake") {
    s.bakeJob.cancel = true;
  } else if (v == "wait-scene") {
    if (s.viewportLoading) return ScriptStep::Again;
  } else if (v == "wait-bake") {
    if (s.bakeJob.start || s.bakeJob.running) return ScriptStep::Again;
    if (s.bakeJob.statusIsError) return fail(s.bakeJob.status);
  } else if (v == "wait-export") {
    if (s.exportJob.start || s.exportJob.running || s.exportJob.encoding) return ScriptStep::Again;
    if (s.exportJob.statusIsError) return fail(s.exportJob.status);
  } else if (v == "part-model" || v == "part-visible" || v == "isolate" || v == "part-texture" || v == "select") {
    // The Parts panel's edits, through the functions its widgets call.
    const ScenePart* p = nullptr;
    if (!scenePart(s, a.args[0], p, error)) return ScriptStep::Failed;
    if (v == "part-model") {
      const auto m = findShadingModel(a.args[1]);
      if (!m) {
        const std::string hint = suggestName(a.args[1], shadingModelNames());
        return fail("unknown shading model '" + a.args[1] + "'" + (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
      }
      setPartModel(s, p->name, *m);
    } else if (v == "part-visible") {
      if (a.args[1] != "yes" && a.args[1] != "no") return fail("part-visible: expected PART yes|no");
      setPartVisible(s, p->name, a.args[1] == "yes");
    } else if (v == "isolate") {
      toggleIsolate(s, p->name);
    } else if (v == "part-texture") {  // part-texture PART SLOT [PATH]: no PATH removes the override
      if (!findTextureSlot(p->model, a.args[1]))
        return fail("the " + std::string(shadingModelInfo(p->model).name) + " model has no texture slot '" + a.args[1] + "'");
      const std::string after = trim(a.rest.substr(a.args[0].size()));
      setPartTexture(s, p->name, a.args[1], trim(after.substr(a.args[1].size())));
    } else {
      selectPart(s, p->name);
    }
  } else if (v == "expect-selected") {
    const std::string want = a.args[0] == "none" ? "" : a.args[0];
    if (s.scene.selected != want)
      return fail("expected " + (want.empty() ? std::string("no part") : want) + " selected, have '" + s.scene.selected + "'");
  } else if (v == "pick-mode") {
    if (a.args[0] != "on" && a.args[0] != "off") return fail("pick-mode: expected on or off");
    s.scene.pickMode = a.args[0] == "on";
  } else if (v == "blendshape") {
    float w;
    if (!toFloat(a.args[1], w) || w < kMinBlendshapeWeight || w > kMaxBlendshapeWeight)
      return fail("blendshape: expected NAME WEIGHT with the weight in [-1, 2]");
    Look l = s.doc.look();
    setBlendshapeWeight(l, a.args[0], w);
    s.doc.applyLook(l);
  } else if (v == "reset-blendshapes") {
    resetBlendshapes(s);
  } else if (v == "blendshape-filter") {
    s.scene.blendshapeFilter = a.rest;
  } else if (v == "frame") {
    if (auto e = frameView(s, a.args[0]); !e.empty()) return fail(e);
  } else if (v == "expect-part") {  // expect-part PART MODEL [visible|hidden]
    const ScenePart* p = nullptr;
    if (!scenePart(s, a.args[0], p, error)) return ScriptStep::Failed;
    if (a.args[1] != shadingModelInfo(p->model).name)
      return fail("expected part " + p->name + " to be " + a.args[1] + ", it is " + shadingModelInfo(p->model).name +
                  " (" + p->modelSource + ")");
    if (a.args.size() == 3 && (a.args[2] == "visible") != p->visible)
      return fail("expected part " + p->name + " to be " + a.args[2]);
  } else if (v == "expect-warning") {
    bool found = false;
    for (const std::string& w : s.scene.warnings) found |= w.find(a.rest) != std::string::npos;
    if (!found) {
      std::string have;
      for (const std::string& w : s.scene.warnings) have += (have.empty() ? "" : " | ") + w;
      return fail("expected a scene warning containing '" + a.rest + "', have '" + have + "'");
    }
  } else if (v == "expect-message") {
    if (s.message.find(a.rest) == std::string::npos)
      return fail("expected the status line to contain '" + a.rest + "', have '" + s.message + "'");
  } else if (v == "expect-scene") {
    if (!s.scene.built || s.scene.parts.source.find(a.rest) == std::string::npos)
      return fail("expected the scene '" + a.rest + "', have '" + (s.scene.built ? s.scene.parts.source : "") + "'");
  } else if (v == "reference") {  // the toolbar's Reference B checkbox
    if (a.args[0] != "on" && a.args[0] != "off") return fail("reference: expected on or off");
    setReferenceB(s, a.args[0] == "on");
  } else if (v == "reference-brdf") {
    if (a.args[0] != "physical" && a.args[0] != "spec") return fail("reference-brdf: expected physical or spec");
    s.compare.reference.brdf = a.args[0] == "spec" ? 1 : 0;
  } else if (v == "reference-spp") {
    float n;
    if (!toFloat(a.args[0], n) || n < 1 || n > float(1 << 20) || n != std::floor(n))
      return fail("reference-spp: expected a whole number of samples, 1..1048576");
    s.compare.reference.targetSpp = int(n);
  } else if (v == "reference-scale") {
    float f;
    if (!toFloat(a.args[0], f) || f <= 0.0f || f > 1.0f) return fail("reference-scale: expected a fraction in (0, 1]");
    s.compare.reference.scale = f;
  } else if (v == "wait-reference" || v == "expect-reference-below" || v == "expect-reference-runs") {
    const ReferenceView& ref = s.compare.reference;
    float n;
    if (!toFloat(a.args[0], n) || n < 0) return fail(v + ": expected a number");
    if (!referenceIsB(s.compare)) return fail(v + ": the reference is off (reference on first)");
    if (v == "expect-reference-below") {
      if (ref.samples >= int(n))
        return fail("expected fewer than " + a.args[0] + " samples of the current look, have " + std::to_string(ref.samples));
    } else if (v == "expect-reference-runs") {
      if (ref.runs != int(n)) return fail("expected " + a.args[0] + " traces started, have " + std::to_string(ref.runs));
    } else {  // waits for N samples per pixel of the current look (or the target, when lower)
      if (!ref.error.empty()) return fail(ref.error);
      if (ref.samples < std::min(int(n), ref.targetSpp) || ref.restarting) {
        if (ref.paused) return fail("wait-reference: the reference is paused (the view shows A only)");
        s.scriptWaitsForJob = true;
        return ScriptStep::Again;
      }
      showMessage(s, "reference: " + referenceStatusText(ref));
    }
  } else if (v == "quit") {
    return ScriptStep::Quit;
  }
  return ScriptStep::Next;
}

}  // namespace eyetooth::editor
