// eyetooth: look development for real-time eyes and teeth (Chiang & Fyffe 2010).
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/huge_pages.h"
#include "render/core/params.h"

#ifndef EYETOOTH_VERSION
#define EYETOOTH_VERSION "0.0.0"
#endif

namespace eyetooth {

void printError(const std::string& msg) { std::fprintf(stderr, "eyetooth: %s\n", msg.c_str()); }

namespace {

const Command kCommands[] = {
    {"render", "Render one image of a look (headless)", cmdRender},
    {"edit", "Open the look-development editor", cmdEdit},
    {"preset", "Validate or show preset files", cmdPreset},
    {"turntable", "Render a turntable frame sequence (EXR layers, PNG, MP4)", cmdTurntable},
    {"scene", "Describe a scene's parts, shading models, eyes and material ids", cmdScene},
    {"bench", "Measure render-only versus export time per frame (JSON)", cmdBench},
    {"mesh", "Convert mesh files to glb, or show their parts, units and blendshapes", cmdMesh},
    {"env", "Export the built-in environments, or show a map's dominant light", cmdEnv},
    {"bake", "Bake hybrid normal maps with the Virtual Light Stage (Embree, CPU)", cmdBake},
    {"compare", "Compare two images: MAE, RMSE and SSIM over the image and per material", cmdCompare},
    {"warm", "Compile a look's shader variants into the GL driver's cache (the editor's first start)", cmdWarm},
};

void printUsage(FILE* f) {
  std::fprintf(f,
               "usage: eyetooth <command> [options]\n\n"
               "Realistic real-time eyes and teeth (Chiang & Fyffe 2010): a look-development tool.\n\n"
               "commands:\n");
  for (auto& c : kCommands) std::fprintf(f, "  %-10s %s\n", c.name, c.summary);
  std::fprintf(f, "\nRun 'eyetooth <command> --help' (or -h) for a command's options.\n"
                  "  -h, --help   this message\n  --version    print the version\n");
}

}  // namespace
}  // namespace eyetooth

int main(int argc, char** argv) {
  using namespace eyetooth;
  if (argc < 2) {
    printUsage(stderr);
    return kExitUsage;
  }
  const std::string first = argv[1];
  if (first == "--help" || first == "-h" || first == "help") {
    printUsage(stdout);
    return kExitOk;
  }
  if (first == "--version") {
    std::printf("eyetooth %s\n", EYETOOTH_VERSION);
    return kExitOk;
  }
  reexecWithHugePages(argv);  // returns in the re-executed process (app/huge_pages.cpp)
  std::vector<std::string> names;
  for (auto& c : kCommands) {
    if (first == c.name) return c.run(std::vector<std::string>(argv + 2, argv + argc));
    names.push_back(c.name);
  }
  const std::string hint = suggestName(first, names);
  printError("unknown command '" + first + "' (" + (hint.empty() ? "see eyetooth --help" : "did you mean '" + hint + "'?") +
             ")");
  return kExitUsage;
}
