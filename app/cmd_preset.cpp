// eyetooth preset validate|show FILE...
#include <cstdint>
#include <cstdio>

#include "app/cli_args.h"
#include "app/commands.h"
#include "render/core/preset.h"

namespace eyetooth {

int cmdPreset(const std::vector<std::string>& args) {
  const char* usage =
      "usage: eyetooth preset validate FILE...   check presets; every problem is listed with its JSON path\n"
      "       eyetooth preset show FILE          print the resolved look (every parameter) as JSON\n"
      "       eyetooth preset defaults           print the all-defaults preset\n"
      "       eyetooth preset params             every parameter: name, type, default, range, unit, help\n";
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::fprintf(args.empty() ? stderr : stdout, "%s\n%s", usage, cli::formatOptions({}).c_str());
    return args.empty() ? kExitUsage : kExitOk;
  }
  const std::string verb = args[0];
  cli::ParsedArgs parsed;  // no options but --help; files may be many
  if (auto e = cli::parseArgs({}, {args.begin() + 1, args.end()}, parsed, SIZE_MAX); !e.empty()) {
    printError("preset " + verb + ": " + e);
    return kExitUsage;
  }
  if (parsed.has("help")) return cmdPreset({"--help"});
  const std::vector<std::string>& files = parsed.positionals;
  if (verb == "validate") {
    if (files.empty()) { printError("preset validate: no files given"); return kExitUsage; }
    int bad = 0;
    for (auto& f : files) {
      Look look;
      try {
        loadPresetFile(f, look);
        std::printf("%s: ok\n", f.c_str());
      } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        ++bad;
      }
    }
    return bad ? kExitUsage : kExitOk;
  }
  if (verb == "show") {
    if (files.size() != 1) { printError("preset show: expected one file"); return kExitUsage; }
    Look look;
    try {
      loadPresetFile(files[0], look);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return kExitUsage;
    }
    std::fputs(serializePreset(look).c_str(), stdout);
    return kExitOk;
  }
  if (verb == "defaults") {
    std::fputs(serializePreset(Look()).c_str(), stdout);
    return kExitOk;
  }
  if (verb == "params") {
    for (const auto& d : paramTable()) {
      std::printf("%-32s %-7s default %-18s", d.name.c_str(), paramTypeName(d.type),
                  formatParamValue(*findParam(d.name), d.def).c_str());
      if (d.type == ParamType::Float || d.type == ParamType::Int || d.type == ParamType::Vec3)
        std::printf(" range [%g, %g]", d.min, d.max);
      if (d.type == ParamType::Enum) {
        std::string opts;
        for (auto& o : d.options) opts += (opts.empty() ? "" : "|") + o;
        std::printf(" options %s", opts.c_str());
      }
      if (!d.unit.empty()) std::printf(" unit %s", d.unit.c_str());
      std::printf("  %s\n", d.help.c_str());
    }
    return kExitOk;
  }
  printError("preset: unknown action '" + verb + "' (validate, show, defaults, params)");
  return kExitUsage;
}

}  // namespace eyetooth
