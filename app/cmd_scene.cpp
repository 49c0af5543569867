// eyetooth scene show [FILE] [--preset P] [--set ...] [--json]: every part of a scene
// (name, material, triangles, shading model and where it came from), the fitted eyes and
// teeth, and the material ids of the `material` AOV. GL-free: the scene is built on the CPU.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/look_args.h"
#include "render/core/framing.h"
#include "render/core/scene_parts.h"

namespace eyetooth {

namespace {

nlohmann::ordered_json vec(const glm::vec3& v) { return {v.x, v.y, v.z}; }

}  // namespace

int cmdScene(const std::vector<std::string>& argv) {
  const std::vector<cli::OptionSpec> specs = {
      {"json", "", "Print JSON: parts, eyes, dentitions, blendshapes and the material ids", false, "Output"},
      presetOption(),
      setOption(),
  };
  cli::ParsedArgs args;
  if (argv.empty() || argv[0] != "show") {
    if (!argv.empty() && (argv[0] == "--help" || argv[0] == "-h")) {
      std::printf("usage: eyetooth scene show [FILE] [-p FILE] [--set NAME=VALUE]... [--json]\n\n"
                  "Describes the scene's parts; without FILE the preset's scene, or the default head.\n\n%s",
                  cli::formatOptions(specs).c_str());
      return kExitOk;
    }
    printError("scene: expected 'show' (eyetooth scene show [FILE] [--json])");
    return kExitUsage;
  }
  if (auto e = cli::parseArgs(specs, std::vector<std::string>(argv.begin() + 1, argv.end()), args, 1); !e.empty()) {
    printError("scene show: " + e);
    return kExitUsage;
  }
  if (args.has("help")) return cmdScene({"--help"});
  Look look;
  if (auto e = lookFromArgs(args, look); !e.empty()) {
    printError(e);
    return kExitUsage;
  }
  if (!args.positionals.empty()) {
    std::error_code ec;
    const auto abs = std::filesystem::absolute(args.positionals[0], ec);
    look[P::scene_mesh].path = ec ? args.positionals[0] : abs.string();
  }
  SceneBuilder builder;
  const SceneParts* s = nullptr;
  try {
    s = &builder.build(look);
  } catch (const std::exception& e) {
    printError(std::string("scene show: ") + e.what());
    return kExitUsage;
  }
  if (args.has("json")) {
    nlohmann::ordered_json j;
    j["source"] = s->source;
    j["units"] = s->unitsNote;
    j["parts"] = nlohmann::ordered_json::array();
    for (const ScenePart& p : s->parts) {
      const ShadingModelInfo& m = shadingModelInfo(p.model);
      nlohmann::ordered_json pj = {{"name", p.name},         {"material", p.materialName},
                                   {"triangles", p.triangles()}, {"model", m.name},
                                   {"material_id", m.materialId}, {"source", p.modelSource},
                                   {"visible", p.visible}};
      if (!p.textures.empty()) {
        pj["textures"] = nlohmann::ordered_json::object();
        for (const auto& [slot, ref] : p.textures) pj["textures"][slot] = ref.path.empty() ? "(embedded)" : ref.path;
      }
      if (p.eye >= 0) pj["eye"] = p.eye;
      j["parts"].push_back(pj);
    }
    j["eyes"] = nlohmann::ordered_json::array();
    for (const SceneEye& e : s->eyes) {
      nlohmann::ordered_json ej = {{"side", e.subjectRight ? "right" : "left"},
                                   {"centre_mm", vec(e.centre)},
                                   {"radius_mm", e.radius},
                                   {"gaze", vec(glm::normalize(glm::vec3(e.eyeToWorld[2])))},
                                   {"apex_mm", vec(e.apex)},
                                   {"fitted", e.fitted}};
      // Eye-local millimetres (z along the gaze from the centre), as the shader uses them.
      ej["limbus_radius_mm"] = e.shape.x;
      ej["limbus_z_mm"] = e.geometry.y;
      ej["iris_plane_z_mm"] = e.geometry.z;
      ej["apex_z_mm"] = e.geometry.x;
      ej["cap_height_mm"] = e.geometry.w;
      ej["cornea_apex_radius_mm"] = e.shape.y;
      if (e.fitted) {
        auto num = [](double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(); };
        ej["geometry"] = e.geometryFromMesh ? "mesh" : "sphere (eye.fit)";
        ej["fit"] = {{"inliers", e.fit.inliers},
                     {"rms_mm", e.fit.rms},
                     {"axis_from", e.fit.axisFrom},
                     {"limbus_from", e.fit.limbusFrom},
                     {"limbus_radius_mm", num(e.fit.limbusRadius)},
                     {"limbus_z_mm", num(e.fit.limbusZ)},
                     {"iris_plane_z_mm", num(e.fit.irisZ)},
                     {"apex_z_mm", num(e.fit.apexZ)},
                     {"cornea_rim_radius_mm", num(e.fit.ringRadius)}};
      }
      j["eyes"].push_back(ej);
    }
    j["dentitions"] = nlohmann::ordered_json::array();
    for (const SceneDentition& d : s->dentitions) {
      nlohmann::ordered_json dj = {{"layout", d.proceduralUv ? "generated" : "fitted"}};
      for (int k = 0; k < 2; ++k)
        dj[k == 0 ? "upper" : "lower"] = {{"cylinder_point_mm", vec(d.cylinderPoint[k])},
                                          {"cylinder_axis", vec(d.cylinderAxis[k])}};
      if (d.teethUv) {
        dj["upper"]["teeth"] = d.fit.teeth[0];
        dj["lower"]["teeth"] = d.fit.teeth[1];
        dj["upper"]["cylinder_radius_mm"] = d.fit.cylinders[0].radius;
        dj["lower"]["cylinder_radius_mm"] = d.fit.cylinders[1].radius;
        dj["upper"]["gum_line_y_mm"] = d.fit.gumLine[0];
        dj["lower"]["gum_line_y_mm"] = d.fit.gumLine[1];
        dj["upper"]["crown_length_mm"] = d.fit.crownLength[0];
        dj["lower"]["crown_length_mm"] = d.fit.crownLength[1];
        dj["occlusal_plane_y_mm"] = d.fit.occlusal;
        dj["split_by"] = d.fit.byComponents ? "connected components" : "height";
      }
      j["dentitions"].push_back(dj);
    }
    j["views"] = nlohmann::ordered_json::object();  // cameras at 16:9 with the look's fov
    for (const std::string& v : viewNames()) {
      Look l = look;
      applyView(*s, v, 16.0f / 9.0f, l);
      j["views"][v] = {{"position", vec(l.v3(P::camera_position))}, {"target", vec(l.v3(P::camera_target))}};
    }
    j["blendshapes"] = s->blendshapes;
    j["material_ids"] = nlohmann::ordered_json::object();
    j["material_ids"]["0"] = "background";
    for (const ShadingModelInfo& m : shadingModels()) j["material_ids"][std::to_string(m.materialId)] = m.name;
    j["warnings"] = s->warnings;
    std::printf("%s\n", j.dump(2).c_str());
    return kExitOk;
  }
  std::printf("scene: %s\n", s->source.c_str());
  if (!s->unitsNote.empty()) std::printf("%s\n", s->unitsNote.c_str());
  std::printf("%-20s %-20s %9s  %-14s %s\n", "part", "material", "triangles", "model", "assigned by");
  for (const ScenePart& p : s->parts)
    std::printf("%-20s %-20s %9zu  %-14s %s%s\n", p.name.c_str(), p.materialName.c_str(), p.triangles(),
                shadingModelInfo(p.model).name, p.modelSource.c_str(), p.visible ? "" : " [hidden]");
  for (const SceneEye& e : s->eyes) {
    const glm::vec3 g = glm::normalize(glm::vec3(e.eyeToWorld[2]));
    std::printf("eye (%s, %s): centre (%.2f, %.2f, %.2f) mm, radius %.2f mm, gaze (%.3f, %.3f, %.3f)\n",
                e.subjectRight ? "right" : "left", e.fitted ? "fitted" : "generated", e.centre.x, e.centre.y,
                e.centre.z, e.radius, g.x, g.y, g.z);
    std::printf("  limbus radius %.2f mm at z %.2f, iris plane z %.2f, apex z %.2f (cap %.2f, cornea R %.2f) mm%s\n",
                e.shape.x, e.geometry.y, e.geometry.z, e.geometry.x, e.geometry.w, e.shape.y,
                !e.fitted ? "" : e.geometryFromMesh ? ", from the mesh" : ", from eye.* (eye.fit = sphere)");
    if (e.fitted)
      std::printf("  fit: %zu sclera vertices, rms %.3f mm; axis from the %s; limbus from the %s\n", e.fit.inliers,
                  e.fit.rms, e.fit.axisFrom.c_str(), e.fit.limbusFrom.empty() ? "parameters" : e.fit.limbusFrom.c_str());
  }
  for (const SceneDentition& d : s->dentitions) {
    if (!d.teethUv) continue;
    std::printf("teeth (fitted, split by %s): upper %d teeth, cylinder r %.1f mm, crown %.1f mm; lower %d teeth, "
                "cylinder r %.1f mm, crown %.1f mm; occlusal plane y %.1f mm\n",
                d.fit.byComponents ? "connected components" : "height", d.fit.teeth[0], d.fit.cylinders[0].radius,
                d.fit.crownLength[0], d.fit.teeth[1], d.fit.cylinders[1].radius, d.fit.crownLength[1], d.fit.occlusal);
  }
  if (!s->blendshapes.empty()) {
    std::string names;
    for (const auto& b : s->blendshapes) names += (names.empty() ? "" : ", ") + b;
    std::printf("blendshapes (%zu): %s\n", s->blendshapes.size(), names.c_str());
  }
  std::printf("material ids (the material AOV): 0 background");
  for (const ShadingModelInfo& m : shadingModels()) std::printf(", %d %s", m.materialId, m.name);
  std::printf("\n");
  for (const auto& w : s->warnings) std::fprintf(stderr, "eyetooth: warning: %s\n", w.c_str());
  return kExitOk;
}

}  // namespace eyetooth
