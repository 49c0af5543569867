#include "app/look_args.h"

#include <filesystem>
#include <stdexcept>

#include "app/shared_options.h"
#include "render/core/preset.h"

namespace eyetooth {

cli::OptionSpec presetOption() {
  return {"preset", "FILE", "Look preset (JSON); absent keys keep their defaults", false, "Look"};
}

cli::OptionSpec meshOption() {
  return {"mesh", "FILE", "Render this head (.obj, .gltf, .glb) instead of the preset's scene; framed on the face",
          false, "Look"};
}

cli::OptionSpec viewOption() {
  return {"view", "NAME",
          "Camera view from the scene's bounds: face, eyes, eye_right, eye_left, mouth, three_quarter, profile", false,
          "Look"};
}

cli::OptionSpec setOption() {
  return {"set", "NAME=VALUE",
          "Override one look parameter, e.g. --set post.exposure=1 or --set blendshapes.jawOpen=0.3", true, "Look"};
}

std::vector<cli::OptionSpec> lookOptionSpecs() {
  return {presetOption(), meshOption(), viewOption(), setOption(), glOption(), verboseOption()};
}

std::string lookFromArgs(const cli::ParsedArgs& args, Look& look) {
  if (args.has("preset")) {
    try {
      loadPresetFile(args.get("preset"), look);
    } catch (const std::exception& e) {
      return e.what();
    }
  }
  if (args.has("mesh")) {
    const std::string mesh = args.get("mesh");
    std::error_code ec;
    const auto abs = std::filesystem::absolute(mesh, ec);
    look[P::scene_mesh].path = ec ? mesh : abs.string();
  }
  for (auto& s : args.all("set"))
    if (auto e = applyOverride(s, look); !e.empty()) return e;
  // A file named on the command line is relative to the working directory, not the preset's folder.
  absolutizeOverridePaths(args.all("set"), look);
  return "";
}

std::string viewFromArgs(const cli::ParsedArgs& args) {
  if (args.has("view")) return args.get("view");
  return args.has("mesh") ? "face" : "";
}

}  // namespace eyetooth
