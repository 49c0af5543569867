#include "app/look_args.h"

#include <stdexcept>

#include "render/core/preset.h"

namespace eyetooth {

std::vector<cli::OptionSpec> lookOptionSpecs() {
  return {
      {"preset", "FILE", "Look preset (JSON); absent keys keep their defaults"},
      {"set", "NAME=VALUE", "Override one look parameter, e.g. --set post.exposure=1", true},
      {"gl", "PLATFORM", "Headless GL: auto (default), device (EGL GPU), surfaceless (Mesa); env EYETOOTH_GL"},
      {"verbose", "", "Print the GL renderer and timings"},
  };
}

std::string lookFromArgs(const cli::ParsedArgs& args, Look& look) {
  if (args.has("preset")) {
    try {
      loadPresetFile(args.get("preset"), look);
    } catch (const std::exception& e) {
      return e.what();
    }
  }
  for (auto& s : args.all("set"))
    if (auto e = applyOverride(s, look); !e.empty()) return e;
  return "";
}

}  // namespace eyetooth
