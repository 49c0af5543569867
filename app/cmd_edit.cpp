// eyetooth edit: the look-development editor (app/editor/, docs/EDITOR.md).
#include <cstdio>
#include <fstream>
#include <sstream>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/look_args.h"
#include "app/editor/editor_app.h"
#include "render/gl/renderer.h"

namespace eyetooth {

int cmdEdit(const std::vector<std::string>& argv) {
  const std::vector<cli::OptionSpec> specs = cli::join({
      cli::group("Editor", {
          {"script", "FILE", "Run an action script, one action per frame (docs/EDITOR.md)"},
          {"size", "WxH", "Window size in pixels (default: as last time, else 1600x900)"},
          {"no-config", "", "Neither read nor write $XDG_CONFIG_HOME/eyetooth/editor.ini (tests)"},
          {"frame-log", "FILE", "At exit, write every frame's time as JSON: per script `mark`, and the longest"},
          {"no-shader-warmup", "", "On a first start on a GL driver, draw at once instead of compiling the first frames' shaders in two `eyetooth warm` processes first (the window then waits for each compile)"},
      }),
      {setOption()},
      cli::group("Pipeline", {{"verbose", "", "Print the GL renderer"}}),
  });
  cli::ParsedArgs args;
  if (auto e = cli::parseArgs(specs, argv, args, 1); !e.empty()) {
    printError("edit: " + e);
    return kExitUsage;
  }
  if (args.has("help")) {
    std::printf("usage: eyetooth edit [preset.json | mesh.obj|.gltf|.glb] [--script FILE] [-s WxH]\n"
                "                     [--set NAME=VALUE]...\n\n"
                "Opens the look-development editor (needs a display; see docs/EDITOR.md). A mesh opens\n"
                "into the default look (scene.mesh), framed on the face.\n\n%s",
                cli::formatOptions(specs).c_str());
    return kExitOk;
  }
  editor::EditorOptions opt;
  if (!args.positionals.empty()) opt.presetPath = args.positionals[0];
  opt.overrides = args.all("set");
  opt.noConfig = args.has("no-config");
  opt.verbose = args.has("verbose");
  opt.shaderWarmup = !args.has("no-shader-warmup");
  if (args.has("frame-log")) opt.frameLogPath = args.get("frame-log");
  if (args.has("size")) {
    if (auto e = cli::parseSize(args.get("size"), kMaxImageDim, opt.width, opt.height); !e.empty()) {
      printError("edit: " + e);
      return kExitUsage;
    }
  }
  if (args.has("script")) {
    opt.scriptName = args.get("script");
    std::ifstream in(opt.scriptName, std::ios::binary);
    if (!in) {
      printError("edit: cannot open script " + opt.scriptName);
      return kExitUsage;
    }
    std::ostringstream text;
    text << in.rdbuf();
    if (auto e = editor::parseScript(text.str(), opt.scriptName, opt.script); !e.empty()) {
      printError("edit: " + e);
      return kExitUsage;
    }
  }
  return editor::runEditor(opt);
}

}  // namespace eyetooth
