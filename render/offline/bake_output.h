// Writing a Virtual Light Stage bake: the maps as half-float RGB EXR (what the renderer's
// texture slots load) and bake.json (render/core/baked_maps.h reads it back). Every file is
// written atomically and bake.json last, so a folder is either a complete bake or has no
// manifest; a cancelled bake writes nothing.
#pragma once
#include <string>
#include <vector>

#include "render/offline/light_stage.h"

namespace eyetooth {

struct BakeRunInfo {
  std::string meshIdentity, key;   // bakeMeshIdentity(), bakeKey()
  std::string source;              // SceneParts::source
  LightStageSettings settings;
  double seconds = 0.0;
  uint64_t rays = 0;
  int threads = 0;
  std::string normalFormat = "exr";  // "exr" (half float) or "png" (8-bit: what ships in assets/)
  bool writeUniform = true;          // the uniform-light image (linear EXR); not a texture slot
};

// The parts `wanted` names, in order and each once: a part's name, else every visible part of the
// shading model of that name (skin, teeth, ...). Parts baked in UV space must have usable UVs (eye
// parts bake the iris in its own layout). Returns "" or the first problem, one line naming the
// part ("'fase': the scene has no such part or model (did you mean 'face'?)").
std::string chooseBakeParts(const SceneParts& scene, const std::vector<std::string>& wanted, std::vector<int>& out);

// What bake.json records about a finished run of `look`'s scene.
BakeRunInfo bakeRunInfo(const Look& look, const SceneParts& scene, const LightStageSettings& settings, double seconds,
                        uint64_t rays);

// "" when `dir` exists (created, with its parents, if needed) and a file can be created in it;
// else a one-line reason naming the folder.
std::string prepareBakeFolder(const std::string& dir);

// Writes every part's maps and DIR/bake.json. Throws std::runtime_error naming the file.
void writeBake(const std::string& dir, const std::vector<LightStageMaps>& maps, const BakeRunInfo& info);

// The file of one map: "<part>.<slot>.<ext>" with the part name made file-safe.
std::string bakeMapFileName(const std::string& part, const std::string& slot, const std::string& ext = "exr");

}  // namespace eyetooth
