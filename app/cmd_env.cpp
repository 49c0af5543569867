// eyetooth env export|info: the built-in environments as files (to light another renderer
// the same way, e.g. Blender for docs/LOOKS.md's comparison) and what the shadow pass takes
// from a map (its dominant light, docs/SHADOWS.md).
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "app/cli_args.h"
#include "app/commands.h"
#include "render/core/environment.h"
#include "render/core/image.h"

using json = nlohmann::ordered_json;

namespace eyetooth {

namespace {

const char* kUsage =
    "usage: eyetooth env export OUT.exr|OUT.hdr [--builtin studio|sky] [--width N]\n"
    "       eyetooth env info [FILE] [--builtin studio|sky] [--json]\n\n"
    "export  write a built-in environment (env.builtin) as an equirectangular map\n"
    "        (+y up, image centre = -z; the convention of env.path)\n"
    "info    print a map's size and its dominant light (the direction the environment's\n"
    "        shadow is cast from) and directionality; without FILE, the built-in one\n\n";

std::vector<cli::OptionSpec> specs() {
  return {{"builtin", "NAME", "studio (default) or sky"},
          {"width", "N", "export: width in pixels, 16..8192 (default 1024; height = width / 2)"},
          {"json", "", "info: print JSON"}};
}

bool builtin(const cli::ParsedArgs& a, int width, EnvironmentMap& out) {
  const std::string name = a.get("builtin", "studio");
  if (name == "studio") out = makeStudioEnvironment(width);
  else if (name == "sky") out = makeSkyEnvironment(width);
  else {
    printError("env: --builtin '" + name + "': expected studio or sky");
    return false;
  }
  return true;
}

}  // namespace

int cmdEnv(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::printf("%s%s", kUsage, cli::formatOptions(specs()).c_str());
    return args.empty() ? kExitUsage : kExitOk;
  }
  const std::string sub = args[0];
  cli::ParsedArgs a;
  const std::string err = cli::parseArgs(specs(), {args.begin() + 1, args.end()}, a, 1);
  if (!err.empty()) {
    printError("env " + sub + ": " + err);
    return kExitUsage;
  }
  if (a.has("help")) {
    std::printf("%s%s", kUsage, cli::formatOptions(specs()).c_str());
    return kExitOk;
  }
  if (sub == "export") {
    if (a.positionals.size() != 1) {
      printError("env export: expected one output file");
      return kExitUsage;
    }
    int width = 1024;
    if (a.has("width"))
      if (auto e = cli::parseInteger("width", a.get("width"), 16, 8192, width); !e.empty()) {
        printError("env export: " + e);
        return kExitUsage;
      }
    EnvironmentMap map;
    if (!builtin(a, width, map)) return kExitUsage;
    try {
      writeImage(a.positionals[0], map.equirect);
    } catch (const std::exception& e) {
      printError(e.what());
      return kExitFailure;
    }
    std::printf("wrote %s (%dx%d, %s)\n", a.positionals[0].c_str(), map.equirect.width, map.equirect.height,
                map.source.c_str());
    return kExitOk;
  }
  if (sub == "info") {
    EnvironmentMap map;
    try {
      if (!a.positionals.empty()) map = loadEnvironmentMap(a.positionals[0]);
      else if (!builtin(a, 256, map)) return kExitUsage;
    } catch (const std::exception& e) {
      printError(e.what());
      return kExitUsage;
    }
    const DominantLight d = dominantLight(map);
    const double elevation = std::asin(d.direction.y) * 180.0 / 3.14159265358979323846;
    const double azimuth = std::atan2(d.direction.x, d.direction.z) * 180.0 / 3.14159265358979323846;
    if (a.has("json")) {
      json j;
      j["source"] = map.source;
      j["width"] = map.equirect.width;
      j["height"] = map.equirect.height;
      j["dominant_direction"] = {d.direction.x, d.direction.y, d.direction.z};
      j["dominant_elevation_deg"] = elevation;
      j["dominant_azimuth_deg"] = azimuth;
      j["directionality"] = d.directionality;
      std::printf("%s\n", j.dump(2).c_str());
    } else {
      std::printf("source          %s (%dx%d)\n", map.source.c_str(), map.equirect.width, map.equirect.height);
      std::printf("dominant light  (%.3f, %.3f, %.3f): elevation %.1f deg, azimuth %.1f deg (+x of +z)\n",
                  d.direction.x, d.direction.y, d.direction.z, elevation, azimuth);
      std::printf("directionality  %.3f (0 uniform, 1 a point)\n", d.directionality);
    }
    return kExitOk;
  }
  printError("env: unknown subcommand '" + sub + "' (export, info)");
  return kExitUsage;
}

}  // namespace eyetooth
