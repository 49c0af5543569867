#include "render/offline/bake_output.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <set>
#include <nlohmann/json.hpp>

#include "render/core/atomic_file.h"
#include "render/core/baked_maps.h"
#include "render/core/image.h"
#include "render/core/params.h"
#include "render/core/scene_parts.h"
#include "render/offline/uv_raster.h"

namespace eyetooth {

namespace fs = std::filesystem;

std::string prepareBakeFolder(const std::string& dir) {
  if (dir.empty()) return "no output folder given";
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir, ec)) return dir + ": cannot create the output folder" + (ec ? " (" + ec.message() + ")" : "");
  // A probe: permissions, read-only mounts and full disks all show here, before any work.
  std::string probe = (fs::path(dir) / ".eyetooth-bake-probe-XXXXXX").string();
  const int fd = ::mkstemp(probe.data());
  if (fd < 0) return dir + ": cannot write in the output folder (" + std::strerror(errno) + ")";
  ::close(fd);
  ::unlink(probe.c_str());
  return "";
}

std::string chooseBakeParts(const SceneParts& scene, const std::vector<std::string>& wanted, std::vector<int>& out) {
  out.clear();
  std::set<int> seen;
  auto take = [&](size_t i) {
    if (seen.insert(int(i)).second) out.push_back(int(i));
  };
  for (const std::string& w : wanted) {
    bool any = false;
    for (size_t i = 0; i < scene.parts.size(); ++i)
      if (scene.parts[i].name == w) any = true, take(i);
    if (!any)
      if (auto m = findShadingModel(w))
        for (size_t i = 0; i < scene.parts.size(); ++i)
          if (scene.parts[i].model == *m && scene.parts[i].visible) any = true, take(i);
    if (!any) {
      std::vector<std::string> names;
      for (const ScenePart& p : scene.parts) names.push_back(p.name);
      for (const std::string& n : shadingModelNames()) names.push_back(n);
      std::string msg = "'" + w + "': the scene has no such part or model";
      if (auto s = suggestName(w, names); !s.empty()) msg += " (did you mean '" + s + "'?)";
      return msg;
    }
  }
  for (int i : out) {
    const ScenePart& p = scene.parts[size_t(i)];
    if (p.eye >= 0) continue;  // eyes bake the iris in its own polar layout
    const std::string why = p.mesh ? uvLayoutProblem(*p.mesh) : "it has no mesh";
    if (!why.empty()) return "part " + p.name + " cannot be baked in texture space: " + why;
  }
  return "";
}

BakeRunInfo bakeRunInfo(const Look& look, const SceneParts& scene, const LightStageSettings& settings, double seconds,
                        uint64_t rays) {
  BakeRunInfo info;
  info.meshIdentity = bakeMeshIdentity(look);
  info.key = bakeKey(look);
  info.source = scene.source;
  info.settings = settings;
  info.seconds = seconds;
  info.rays = rays;
  info.threads = settings.threadCount();
  return info;
}

std::string bakeMapFileName(const std::string& part, const std::string& slot, const std::string& ext) {
  std::string safe;
  for (char c : part) safe += (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-') ? c : '_';
  return safe + "." + slot + "." + ext;
}

void writeBake(const std::string& dir, const std::vector<LightStageMaps>& maps, const BakeRunInfo& info) {
  nlohmann::json j;
  j["eyetooth_bake"] = kBakeVersion;
  j["key"] = info.key;
  j["mesh"] = info.meshIdentity;
  j["source"] = info.source;
  j["made_by"] = std::string("eyetooth ") + EYETOOTH_VERSION + " bake (Virtual Light Stage, spec section 2)";
  j["method"] =
      "texture-space render under the light stage's gradient conditions P_i(w) = (w_i + 1)/2 and P_c = 1 "
      "(Ma et al. 2007): cosine-weighted paths with Lambertian interreflection, subsurface scattering by "
      "Christensen & Burley 2015 diffusion profiles gathered over the texels, diffuse normals "
      "normalize(2 I_i / I_c - 1) per colour channel (docs/VIRTUAL_LIGHT_STAGE.md)";
  j["encoding"] =
      "normal maps: tangent-space unit normals (tangent, bitangent = cross(n, t) * w, n), texel = 0.5 + 0.5 n, "
      "RGB (half-float EXR, or 8-bit PNG holding the same 0..1 values, no sRGB curve), row 0 = v 1; uniform: linear RGB radiance under a white sphere of radiance 1";
  const LightStageSettings& s = info.settings;
  j["settings"] = {{"size", s.size},         {"samples", s.samples},
                   {"seed", s.seed},         {"bounces", s.bounces},
                   {"scattering", s.scattering}, {"detail_scale_mm", s.detailScaleMm},
                   {"detail_strength", s.detailStrength}, {"gutter", s.gutter}};
  j["seconds"] = info.seconds;
  j["rays"] = info.rays;
  j["rays_per_second"] = info.seconds > 0 ? double(info.rays) / info.seconds : 0.0;
  j["threads"] = info.threads;
  nlohmann::json parts = nlohmann::json::object();
  static const char* kSlots[4] = {"normal_diffuse_r", "normal_diffuse_g", "normal_diffuse_b", "normal_specular"};
  ImageWriteOptions o;
  o.exrCompression = "zip";
  for (const LightStageMaps& m : maps) {
    nlohmann::json pj;
    pj["model"] = shadingModelInfo(m.model).name;
    nlohmann::json tex = nlohmann::json::object();
    const std::string ext = info.normalFormat == "png" ? "png" : "exr";
    if (m.irisMap) {
      const std::string file = bakeMapFileName(m.part, "normal_iris", ext);
      writeImage((fs::path(dir) / file).string(), m.irisNormal, o);
      tex["normal_iris"] = file;
    } else {
      for (int i = 0; i < 4; ++i) {
        const std::string file = bakeMapFileName(m.part, kSlots[i], ext);
        writeImage((fs::path(dir) / file).string(), i < 3 ? m.normalDiffuse[i] : m.normalSpecular, o);
        tex[kSlots[i]] = file;
      }
    }
    pj["textures"] = tex;
    if (info.writeUniform) {
      const std::string uni = bakeMapFileName(m.part, "uniform");
      writeImage((fs::path(dir) / uni).string(), m.uniform, o);
      pj["uniform"] = uni;
    }
    pj["medium"] = {{"name", m.medium.name},
                    {"sigma_a_per_mm", {m.medium.absorption.x, m.medium.absorption.y, m.medium.absorption.z}},
                    {"sigma_s_reduced_per_mm",
                     {m.medium.reducedScattering.x, m.medium.reducedScattering.y, m.medium.reducedScattering.z}},
                    {"ior", m.medium.ior},
                    {"source", m.medium.source}};
    pj["profile_d_mm"] = {m.profileD.x, m.profileD.y, m.profileD.z};
    pj["texels_covered"] = m.texelsCovered;
    pj["texels_overlapping"] = m.texelsOverlapping;
    pj["texel_size"] = m.texelWorldSize;
    if (m.model == ShadingModel::Skin) pj["detail"] = m.detailResolved ? "applied" : "skipped: pores closer than 3 texels";
    pj["rays"] = m.rays;
    pj["seconds"] = m.seconds;
    parts[m.part] = pj;
  }
  j["parts"] = parts;
  writeFileAtomically((fs::path(dir) / kBakeManifestName).string(), j.dump(2) + "\n");
}

}  // namespace eyetooth
