#include "render/core/baked_maps.h"
#include "render/core/cache_dir.h"

#include <sys/stat.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "render/core/atomic_file.h"
#include "render/core/fnv.h"
#include "render/core/params.h"
#include "render/core/scene_parts.h"
#include "render/core/shading_models.h"

namespace eyetooth {

namespace fs = std::filesystem;

const BakedPart* BakeManifest::find(const std::string& part) const {
  for (const BakedPart& p : parts)
    if (p.part == part) return &p;
  return nullptr;
}

std::optional<BakeManifest> readBakeManifest(const std::string& dir, std::string* error) {
  const std::string path = (fs::path(dir) / kBakeManifestName).string();
  auto fail = [&](const std::string& m) -> std::optional<BakeManifest> {
    if (error) *error = path + ": " + m;
    return std::nullopt;
  };
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return fail("no bake here");
  try {
    const nlohmann::json j = nlohmann::json::parse(readFile(path, size_t(1) << 20));
    if (!j.is_object() || !j.contains("eyetooth_bake")) return fail("not a bake manifest (no \"eyetooth_bake\")");
    BakeManifest m;
    m.dir = dir;
    m.key = j.value("key", "");
    m.meshIdentity = j.value("mesh", "");
    if (!j.contains("parts") || !j["parts"].is_object()) return fail("\"parts\" must be an object");
    for (const auto& [name, pj] : j["parts"].items()) {
      BakedPart bp;
      bp.part = name;
      bp.model = pj.value("model", "");
      if (pj.contains("textures") && pj["textures"].is_object())
        for (const auto& [slot, file] : pj["textures"].items()) {
          if (!file.is_string()) return fail("parts." + name + ".textures." + slot + " must be a string");
          bp.textures[slot] = (fs::path(dir) / file.get<std::string>()).string();
        }
      if (pj.contains("uniform") && pj["uniform"].is_string())
        bp.uniform = (fs::path(dir) / pj["uniform"].get<std::string>()).string();
      m.parts.push_back(std::move(bp));
    }
    return m;
  } catch (const std::exception& e) {
    return fail(e.what());
  }
}

namespace {

std::string fileIdentity(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return path + "|missing";
  return path + "|" + std::to_string(st.st_size) + "|" + std::to_string(st.st_mtime);
}


}  // namespace

std::string bakeMeshIdentity(const Look& look) {
  std::string id;
  if (!look.path(P::scene_mesh).empty())
    id = "mesh:" + fileIdentity(fs::absolute(resolveLookPath(look, look.path(P::scene_mesh))).lexically_normal().string());
  else if (look.i(P::scene_model) == 4)
  {
    // No path or mtime: the same shipped head in every checkout.
    std::error_code ec;
    const auto size = fs::file_size(defaultHeadPath(), ec);
    id = "head:" + fs::path(defaultHeadPath()).filename().string() + "|" + std::to_string(ec ? 0 : size);
  }
  else
    id = "generated:" + paramDesc(P::scene_model).options[size_t(look.i(P::scene_model))];
  // What shapes the geometry: units, subdivision, the generators' and the eyes' parameters.
  for (const ParamDesc& d : paramTable()) {
    if (d.group != "scene" && d.group != "eye" && d.group != "teeth") continue;
    if (d.name == "scene.rotation_y") continue;
    const P id2 = *findParam(d.name);
    const ParamValue& v = look[id2];
    id += "|" + d.name + "=" + std::to_string(v.v.x) + "," + std::to_string(v.v.y) + "," + std::to_string(v.v.z) +
          "," + std::to_string(v.i) + "," + v.path;
  }
  for (const auto& [name, w] : look.blendshapes)
    if (w != 0.0f) id += "|b:" + name + "=" + std::to_string(w);
  return id;
}

std::string bakeKey(const Look& look) {
  std::string k = "v" + std::to_string(kBakeVersion) + "|" + bakeMeshIdentity(look);
  for (const ParamDesc& d : paramTable()) {
    if (d.group != "bake" || d.name == "bake.use") continue;
    const ParamValue& v = look[*findParam(d.name)];
    k += "|" + d.name + "=" + std::to_string(v.v.x) + "," + std::to_string(v.i);
  }
  return hex16(fnv1a64(k, kFnv64LegacyBasis));
}

std::string bakeCacheDir() { return eyetoothCacheDir("bakes"); }

std::string bakeCachePath(const Look& look) {
  const std::string d = bakeCacheDir();
  return d.empty() ? "" : d + "/" + bakeKey(look);
}

std::string shippedBakeDir() { return (fs::path(defaultHeadPath()).parent_path() / "baked").string(); }

void attachBakedMaps(const Look& look, SceneParts& scene) {
  scene.bakeNote.clear();
  if (!look.b(P::bake_use)) return;
  std::optional<BakeManifest> m;
  if (const std::string cached = bakeCachePath(look); !cached.empty()) m = readBakeManifest(cached);
  if (!m && look.path(P::scene_mesh).empty() && look.i(P::scene_model) == 4) {
    std::string err;
    m = readBakeManifest(shippedBakeDir(), &err);
    if (!m) {
      scene.warnings.push_back("the ICT head's baked maps are missing (" + err + "); shading unbaked");
      return;
    }
  }
  if (!m) return;
  int slots = 0;
  for (ScenePart& p : scene.parts) {
    const BakedPart* bp = m->find(p.name);
    if (!bp) continue;
    for (const auto& [slot, file] : bp->textures) {
      if (!findTextureSlot(p.model, slot) || p.textures.count(slot)) continue;  // the preset's own maps win
      TextureRef ref;
      ref.path = file;
      p.textures[slot] = ref;
      ++slots;
    }
  }
  scene.bakeNote = "baked maps: " + std::to_string(slots) + " slots from " + m->dir;
}

}  // namespace eyetooth
