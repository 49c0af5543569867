#include "app/shared_options.h"

namespace eyetooth {

cli::OptionSpec glOption() {
  return {"gl", "PLATFORM", "Headless GL: auto (default), device (EGL GPU), surfaceless (Mesa); env EYETOOTH_GL", false,
          "Pipeline"};
}

cli::OptionSpec verboseOption() { return {"verbose", "", "Print the GL renderer and timings", false, "Pipeline"}; }

cli::OptionSpec quietOption() { return {"quiet", "", "No progress output", false, "Pipeline"}; }

cli::OptionSpec threadsOption() {
  return {"threads", "N", "Worker threads, 1..256 (default: all cores)", false, "Pipeline"};
}

cli::OptionSpec memoryLimitOption() {
  return {"memory-limit", "SIZE",
          "Refuse jobs whose memory estimate exceeds SIZE (e.g. 8G, 50%; default 3/4 of RAM, env "
          "EYETOOTH_MEMORY_LIMIT)",
          false, "Pipeline"};
}

cli::OptionSpec imageSizeOption() {
  return {"size", "WxH", "Image size in pixels (default 1280x720)", false, "Output"};
}

cli::OptionSpec supersampleOption() {
  return {"supersample", "S", "1 (default), 2, 3 or 4: render S*S samples a pixel and filter down", false, "Quality"};
}

std::string glFromArgs(const cli::ParsedArgs& args, HeadlessOptions& gl) {
  if (args.has("gl") && !parseHeadlessPlatform(args.get("gl"), gl.platform))
    return "--gl '" + args.get("gl") + "' is not one of auto, device, surfaceless";
  return "";
}

std::string supersampleFromArgs(const cli::ParsedArgs& args, int& ss) {
  if (!args.has("supersample")) return "";
  const std::string v = args.get("supersample");
  if (v.size() != 1 || v[0] < '1' || v[0] > '4') return "--supersample '" + v + "' is not one of 1, 2, 3, 4";
  ss = v[0] - '0';
  return "";
}

std::string threadsFromArgs(const cli::ParsedArgs& args, int& threads) {
  if (!args.has("threads")) return "";
  return cli::parseInteger("threads", args.get("threads"), 1, 256, threads);
}

}  // namespace eyetooth
