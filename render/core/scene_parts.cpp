#include "render/core/mesh_preview.h"
#include "render/core/scene_parts.h"

#include "render/core/baked_maps.h"

#include <glm/gtc/matrix_transform.hpp>
#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>

#include "render/core/eye_fit.h"
#include "render/core/eye_model.h"
#include "render/core/params.h"
#include "render/core/part_mapping.h"
#include "render/core/teeth_fit.h"
#include "render/core/teeth_model.h"

namespace eyetooth {

namespace {

enum SceneModel { kSphere = 0, kEyes = 1, kTeeth = 2, kEyesTeeth = 3, kHead = 4 };  // scene.model's options

glm::vec3 transformPoint(const glm::mat4& m, const glm::vec3& p) { return glm::vec3(m * glm::vec4(p, 1.0f)); }

// Eye-local -> world frame with +z along `axis`, +y as close to world up as possible.
glm::mat4 eyeFrame(const glm::vec3& centre, glm::vec3 axis) {
  axis = glm::normalize(axis);
  glm::vec3 up(0, 1, 0);
  if (std::abs(glm::dot(up, axis)) > 0.99f) up = glm::vec3(0, 0, 1);
  const glm::vec3 x = glm::normalize(glm::cross(up, axis));
  const glm::vec3 y = glm::cross(axis, x);
  glm::mat4 m(1.0f);
  m[0] = glm::vec4(x, 0);
  m[1] = glm::vec4(y, 0);
  m[2] = glm::vec4(axis, 0);
  m[3] = glm::vec4(centre, 1);
  return m;
}

// Gaze rotation of one eye (yaw about +y, + looks to image right; pitch, + looks up).
glm::mat4 gaze(float yawDeg, float pitchDeg) {
  glm::mat4 m = glm::rotate(glm::mat4(1.0f), glm::radians(yawDeg), glm::vec3(0, 1, 0));
  return glm::rotate(m, glm::radians(-pitchDeg), glm::vec3(1, 0, 0));
}

SceneEye makeEye(const EyeGeometry& g, const glm::mat4& eyeToWorld, bool subjectRight, bool fitted) {
  SceneEye e;
  e.eyeToWorld = eyeToWorld;
  e.worldToEye = glm::inverse(eyeToWorld);
  e.geometry = glm::vec4(float(g.apexZ()), float(g.limbusZ()), float(g.irisZ()), float(g.capHeight()));
  e.shape = glm::vec4(float(g.limbusRadius), float(g.corneaApexRadius), float(g.scleraRadius), 0.0f);
  e.centre = transformPoint(eyeToWorld, glm::vec3(0.0f));
  e.apex = transformPoint(eyeToWorld, glm::vec3(0, 0, float(g.apexZ())));
  e.radius = float(g.scleraRadius);
  e.subjectRight = subjectRight;
  e.fitted = fitted;
  e.model = g;
  return e;
}

glm::vec3 centroid(const MeshData& m) {
  glm::dvec3 s(0.0);
  for (const auto& p : m.positions) s += glm::dvec3(p);
  return m.positions.empty() ? glm::vec3(0.0f) : glm::vec3(s / double(m.positions.size()));
}

}  // namespace

std::string defaultHeadPath() {
  if (const char* env = std::getenv("EYETOOTH_ASSET_DIR"); env && *env)
    return std::string(env) + "/ict-facekit/ict-head.glb";
  return std::string(EYETOOTH_ASSET_DIR) + "/ict-facekit/ict-head.glb";
}

struct SceneBuilder::Cache {
  // Loaded file
  std::string assetKey;
  std::shared_ptr<const ImportedAsset> asset;
  std::vector<std::shared_ptr<const MeshData>> baseMeshes;   // per asset part
  std::vector<std::shared_ptr<const MeshData>> morphedMeshes;
  std::vector<float> morphWeights;                           // per asset morph name
  // Generators
  std::shared_ptr<const MeshData> sphere;
  EyeGeometry eyeGeometry;
  std::shared_ptr<const MeshData> eyeball;
  std::string dentitionKey;
  std::shared_ptr<const MeshData> teeth, gums;
  Cylinder cylinders[2];
  // Fits of loaded parts, by the (morphed) meshes they were made from (an eye: its sclera, then
  // every cornea and iris mesh of the scene). The shared_ptrs pin the meshes, so an address is
  // never reused for another mesh while cached.
  struct CachedEyeFit {
    std::vector<std::shared_ptr<const MeshData>> meshes;
    std::optional<EyeFit> fit;
  };
  std::map<std::vector<const MeshData*>, CachedEyeFit> eyeFits;
  std::vector<std::shared_ptr<const MeshData>> dentitionMeshes;  // teeth, then gums
  SceneDentition dentition;
  std::vector<std::shared_ptr<const MeshData>> fittedTeeth;     // the teeth meshes with the fitted layout
  // Last result
  SceneParts scene;
  std::string sceneKey;
  bool hasScene = false;
};

SceneBuilder::SceneBuilder() : cache_(std::make_unique<Cache>()) {}
SceneBuilder::~SceneBuilder() = default;

bool partBounds(const SceneParts& s, ShadingModel m, glm::vec3& lo, glm::vec3& hi) {
  for (int pass = 0; pass < 2; ++pass) {
    lo = glm::vec3(1e30f);
    hi = glm::vec3(-1e30f);
    bool any = false;
    for (const ScenePart& p : s.parts) {
      if (!p.visible || !p.mesh || (pass == 0 && p.model != m)) continue;
      for (const glm::vec3& v : p.mesh->positions) {
        const glm::vec3 w = transformPoint(p.transform, v);
        lo = glm::min(lo, w);
        hi = glm::max(hi, w);
        any = true;
      }
    }
    if (any) return true;
  }
  return false;
}

namespace {

// The generated eyes: two eyeballs in millimetres about the origin, looking down +z.
void addGeneratedEyes(const Look& look, const glm::mat4& head, SceneBuilder::Cache& c, SceneParts& s);

}  // namespace

namespace {

// Everything SceneBuilder::build reads from the look: equal keys give equal scenes.
std::string sceneKey(const Look& look) {
  std::string k = look.baseDir;
  for (P id : {P::scene_model, P::scene_mesh, P::scene_units, P::scene_subdivision, P::scene_blendshape_dir,
               P::scene_rotation_y, P::eye_sclera_radius, P::eye_cornea_apex_radius, P::eye_cornea_eccentricity,
               P::eye_limbus_radius, P::eye_iris_depth, P::eye_interpupillary_distance, P::eye_right_yaw,
               P::eye_right_pitch, P::eye_left_yaw, P::eye_left_pitch, P::eye_fit, P::teeth_position, P::teeth_arch_width,
               P::teeth_arch_depth, P::teeth_arch_shape, P::teeth_variation, P::teeth_wear, P::teeth_seed})
    k += "|" + formatParamValue(id, look[id]);
  for (const auto& [name, w] : look.blendshapes) k += "|b:" + name + "=" + std::to_string(w);
  // Baked maps: on/off, and which bake (a bake finishing in the cache changes the scene).
  if (look.b(P::bake_use)) {
    const std::string cached = bakeCachePath(look);
    std::error_code ec;
    k += "|bake:" + cached + (std::filesystem::exists(cached + "/" + kBakeManifestName, ec) ? "+" : "-");
  }
  for (const auto& [name, o] : look.parts) {
    k += "|p:" + name + "=" + o.model + "," + std::to_string(o.visible);
    for (const auto& [slot, file] : o.textures) k += "," + slot + ":" + file;
  }
  return k;
}

}  // namespace

SceneAssetRequest sceneAssetRequest(const Look& look) {
  SceneAssetRequest r;
  const std::string meshPath = resolveLookPath(look, look.path(P::scene_mesh));
  if (meshPath.empty() && look.i(P::scene_model) != kHead) return r;
  r.path = meshPath.empty() ? defaultHeadPath() : meshPath;
  r.options.units = MeshUnits(look.i(P::scene_units));
  r.options.subdivisionLevels = look.i(P::scene_subdivision);
  r.options.blendshapeDir = resolveLookPath(look, look.path(P::scene_blendshape_dir));
  r.key = r.path + "|" + std::to_string(int(r.options.units)) + "|" + std::to_string(r.options.subdivisionLevels) +
          "|" + r.options.blendshapeDir;
  return r;
}

LoadedSceneAsset loadSceneAsset(const SceneAssetRequest& request) {
  LoadedSceneAsset l;
  auto asset = std::make_shared<ImportedAsset>(importMesh(request.path, request.options));
  for (const ImportedPart& p : asset->parts) {
    auto mesh = std::make_shared<MeshData>(p.mesh);
    if (request.previews && mesh->indices.size() / 3 > kPreviewMinTriangles &&
        modelTakesPreview(mapPartName(p.materialName, p.name).model))
      mesh->previewIndices = previewTriangles(mesh->positions, mesh->indices);
    l.baseMeshes.push_back(std::move(mesh));
  }
  l.asset = std::move(asset);
  l.key = request.key;
  return l;
}

bool SceneBuilder::hasAsset(const std::string& key) const { return !key.empty() && cache_->assetKey == key; }

LoadedSceneAsset SceneBuilder::loadedAsset() const {
  const Cache& c = *cache_;
  LoadedSceneAsset l;
  if (!c.asset) return l;
  l.key = c.assetKey;
  l.asset = c.asset;
  l.baseMeshes = c.baseMeshes;
  return l;
}

void SceneBuilder::adoptAsset(LoadedSceneAsset loaded) {
  Cache& c = *cache_;
  if (!loaded.asset || loaded.key.empty()) return;
  c.baseMeshes = std::move(loaded.baseMeshes);
  c.morphedMeshes = c.baseMeshes;
  c.morphWeights.assign(loaded.asset->morphNames.size(), 0.0f);
  c.asset = std::move(loaded.asset);
  c.assetKey = std::move(loaded.key);
  c.hasScene = false;  // the last scene's parts came from the file before
}

const SceneParts& SceneBuilder::build(const Look& look) {
  Cache& c = *cache_;
  const std::string key = sceneKey(look);
  if (c.hasScene && key == c.sceneKey) return c.scene;  // the editor and every frame call this
  SceneParts s;
  const glm::mat4 head =
      glm::rotate(glm::mat4(1.0f), glm::radians(look.f(P::scene_rotation_y)), glm::vec3(0, 1, 0));
  s.faceFront = glm::vec3(head * glm::vec4(0, 0, 1, 0));
  const EyeGeometry eyeG = EyeGeometry::fromLook(look);

  const std::string meshPath = resolveLookPath(look, look.path(P::scene_mesh));
  const int model = look.i(P::scene_model);
  const SceneAssetRequest request = sceneAssetRequest(look);
  const bool loaded = !request.key.empty();
  if (loaded) {
    // ---- a loaded head ----
    const std::string& path = request.path;
    if (request.key != c.assetKey) adoptAsset(loadSceneAsset(request));  // throws: the cache stays as it was
    const ImportedAsset& a = *c.asset;
    s.source = meshPath.empty() ? "ICT-FaceKit head (" + path + ")" : path;
    s.blendshapes = a.morphNames;
    s.warnings = a.warnings;
    if (a.unitsGuessed)
      s.unitsNote = std::string("units: ") + meshUnitsName(a.units) + ", guessed from a " +
                    std::to_string(a.extentInFileUnits) + "-unit extent (set scene.units to override)";
    else
      s.unitsNote = std::string("units: ") + meshUnitsName(a.units);

    // Blendshape weights: re-apply only to parts whose morphs changed weight.
    std::vector<float> weights(a.morphNames.size(), 0.0f);
    for (const auto& [name, w] : look.blendshapes) {
      auto it = std::find(a.morphNames.begin(), a.morphNames.end(), name);
      if (it == a.morphNames.end()) {
        if (defaultBlendshapes().count(name)) continue;  // the default smile's names, on a mesh without them
        std::string msg = "blendshapes." + name + ": the mesh has no such blendshape";
        if (auto sug = suggestName(name, a.morphNames); !sug.empty()) msg += " (did you mean '" + sug + "'?)";
        s.warnings.push_back(msg);
        continue;
      }
      weights[size_t(it - a.morphNames.begin())] = w;
    }
    for (size_t i = 0; i < a.parts.size(); ++i) {
      const MeshData& base = *c.baseMeshes[i];
      bool changed = false;
      for (const MorphTarget& m : base.morphs)
        if (size_t(m.target) < weights.size() && weights[size_t(m.target)] != c.morphWeights[size_t(m.target)])
          changed = true;
      if (!changed) continue;
      bool any = false;
      for (const MorphTarget& m : base.morphs)
        if (size_t(m.target) < weights.size() && weights[size_t(m.target)] != 0.0f) any = true;
      if (!any) {
        c.morphedMeshes[i] = c.baseMeshes[i];
        continue;
      }
      auto mesh = std::make_shared<MeshData>();
      mesh->uvs = base.uvs;
      mesh->tangents = base.tangents;
      mesh->indices = base.indices;
      // No preview while blendshapes move it: clusters made in the rest pose join vertices a
      // morph pulls apart (the lips of a jaw opening, closed lids that open).
      applyMorphs(base, weights, mesh->positions, mesh->normals);
      c.morphedMeshes[i] = mesh;
    }
    c.morphWeights = weights;

    for (size_t i = 0; i < a.parts.size(); ++i) {
      const ImportedPart& ip = a.parts[i];
      ScenePart p;
      p.name = ip.name;
      p.materialName = ip.materialName;
      const PartAssignment as = mapPartName(ip.materialName, ip.name);
      p.model = as.model;
      p.modelSource = as.source;
      p.mesh = c.morphedMeshes[i];
      p.transform = head;
      if (ip.material >= 0 && size_t(ip.material) < a.materials.size()) {
        const ImportedMaterial& m = a.materials[size_t(ip.material)];
        if (m.baseColorTexture.present()) p.textures["albedo"] = m.baseColorTexture;
        if (m.specularTexture.present()) p.textures["specular"] = m.specularTexture;
        if (m.normalTexture.present())  // an ordinary normal map: all four hybrid normals alike
          for (const char* slot : {"normal_diffuse_r", "normal_diffuse_g", "normal_diffuse_b", "normal_specular"})
            p.textures[slot] = m.normalTexture;
      }
      s.parts.push_back(std::move(p));
    }
  } else if (model == kSphere) {
    if (!c.sphere) c.sphere = std::make_shared<MeshData>(makeUvSphere(1.0f, 256, 128));
    s.source = "the reference sphere";
    ScenePart p;
    p.name = "sphere";
    p.model = ShadingModel::Generic;
    p.modelSource = "generator";
    p.mesh = c.sphere;
    p.transform = head;
    s.parts.push_back(p);
  } else {
    s.source = model == kEyes ? "generated eyes" : model == kTeeth ? "generated dentition" : "generated eyes and teeth";
    if (model == kEyes || model == kEyesTeeth) addGeneratedEyes(look, head, c, s);
    if (model == kTeeth || model == kEyesTeeth) {
      const DentitionParams dp = dentitionFromLook(look);
      const std::string key = std::to_string(dp.archWidth) + "|" + std::to_string(dp.archDepth) + "|" +
                              std::to_string(dp.archShape) + "|" + std::to_string(dp.variation) + "|" +
                              std::to_string(dp.wear) + "|" + std::to_string(dp.seed);
      if (key != c.dentitionKey) {
        const Dentition d = makeDentition(dp);
        c.teeth = std::make_shared<MeshData>(d.teeth);
        c.gums = std::make_shared<MeshData>(d.gums);
        c.cylinders[0] = d.cylinders[0];
        c.cylinders[1] = d.cylinders[1];
        c.dentitionKey = key;
      }
      SceneDentition den;
      for (int k = 0; k < 2; ++k) {
        den.cylinderPoint[k] = glm::vec3(c.cylinders[k].point);
        den.cylinderAxis[k] = glm::vec3(c.cylinders[k].axis);
      }
      s.dentitions.push_back(den);
      const glm::mat4 m = glm::translate(head, look.v3(P::teeth_position));
      for (auto [name, model, mesh] : {std::make_tuple("teeth", ShadingModel::Teeth, c.teeth),
                                       std::make_tuple("gums", ShadingModel::Gums, c.gums)}) {
        ScenePart p;
        p.name = name;
        p.model = model;
        p.modelSource = "generator";
        p.mesh = mesh;
        p.transform = m;
        p.dentition = 0;
        s.parts.push_back(p);
      }
    }
  }

  // ---- the preset's part overrides ----
  for (const auto& entry : look.parts) {
    const std::string& name = entry.first;  // not a structured binding: C++17 lambdas cannot capture one
    const PartOverride& o = entry.second;
    auto it = std::find_if(s.parts.begin(), s.parts.end(), [&](const ScenePart& p) { return p.name == name; });
    if (it == s.parts.end()) {
      std::vector<std::string> names;
      for (const auto& p : s.parts) names.push_back(p.name);
      std::string msg = "parts." + name + ": the scene has no such part";
      if (auto sug = suggestName(name, names); !sug.empty()) msg += " (did you mean '" + sug + "'?)";
      s.warnings.push_back(msg);
      continue;
    }
    if (!o.model.empty())
      if (auto m = findShadingModel(o.model)) {
        it->model = *m;
        it->modelSource = "preset (parts." + name + ".model)";
      }
    if (o.visible >= 0) it->visible = o.visible != 0;
    for (const auto& [slot, file] : o.textures) {
      if (!findTextureSlot(it->model, slot)) {
        s.warnings.push_back("parts." + name + ".textures." + slot + ": the " +
                             shadingModelInfo(it->model).name + " model has no such slot");
        continue;
      }
      TextureRef ref;
      ref.path = resolveLookPath(look, file);
      it->textures[slot] = ref;
    }
  }
  for (ScenePart& p : s.parts)
    if (p.model == ShadingModel::Hidden) p.visible = false;

  // ---- loaded eyes: fit each sclera part (with the cornea and iris parts near it), then give
  // iris and cornea parts their nearest eye ----
  if (loaded) {
    std::vector<const ScenePart*> corneas, irises;
    for (const ScenePart& q : s.parts) {
      if (q.model == ShadingModel::Cornea && q.mesh) corneas.push_back(&q);
      if (q.model == ShadingModel::Iris && q.mesh) irises.push_back(&q);
    }
    const bool fromMesh = look.i(P::eye_fit) == 0;
    for (ScenePart& p : s.parts) {
      if (p.model != ShadingModel::Sclera || !p.mesh) continue;
      std::vector<const MeshData*> key = {p.mesh.get()};
      for (const ScenePart* q : corneas) key.push_back(q->mesh.get());
      key.push_back(nullptr);  // corneas | irises
      for (const ScenePart* q : irises) key.push_back(q->mesh.get());
      auto cached = c.eyeFits.find(key);
      if (cached == c.eyeFits.end()) {
        if (c.eyeFits.size() > 64) c.eyeFits.clear();  // old blendshape states
        EyeFitInput in;
        in.sclera = p.mesh.get();
        Cache::CachedEyeFit entry;
        entry.meshes.push_back(p.mesh);
        for (const ScenePart* q : corneas) in.corneas.push_back(q->mesh.get()), entry.meshes.push_back(q->mesh);
        for (const ScenePart* q : irises) in.irises.push_back(q->mesh.get()), entry.meshes.push_back(q->mesh);
        entry.fit = fitEye(in);
        cached = c.eyeFits.emplace(key, std::move(entry)).first;
      }
      const std::optional<EyeFit>& fit = cached->second.fit;
      if (!fit || fit->radius < 3.0 || fit->radius > 30.0) {
        s.warnings.push_back("part " + p.name + ": no eyeball sphere fits its vertices; shaded as generic");
        p.model = ShadingModel::Generic;
        p.modelSource += " (eye fit failed)";
        continue;
      }
      EyeGeometry g = eyeG;
      g.scleraRadius = fit->radius;
      if (fromMesh) g = eyeGeometryFromFit(*fit, eyeG);
      const bool right = fit->centre.x < 0.0;  // the subject's right eye is on -x (image left)
      const glm::vec3 c3(fit->centre);
      const glm::mat4 rot = right ? gaze(look.f(P::eye_right_yaw), look.f(P::eye_right_pitch))
                                  : gaze(look.f(P::eye_left_yaw), look.f(P::eye_left_pitch));
      const glm::mat4 turn = glm::translate(glm::mat4(1.0f), c3) * rot * glm::translate(glm::mat4(1.0f), -c3);
      const glm::mat4 eyeToObject = turn * eyeFrame(c3, glm::vec3(fit->axis));
      p.eye = int(s.eyes.size());
      SceneEye e = makeEye(g, head * eyeToObject, right, true);
      e.fit = *fit;
      e.geometryFromMesh = fromMesh;
      s.eyes.push_back(e);
      p.transform = head * turn;
    }
    for (ScenePart& p : s.parts) {
      if ((p.model != ShadingModel::Iris && p.model != ShadingModel::Cornea) || !p.mesh) continue;
      const glm::vec3 c3 = transformPoint(head, centroid(*p.mesh));
      float best = 1e30f;
      for (size_t k = 0; k < s.eyes.size(); ++k) {
        const float d = glm::length(s.eyes[k].centre - c3);
        if (d < best) best = d, p.eye = int(k);
      }
      if (p.eye < 0) {
        p.model = ShadingModel::Generic;
        p.modelSource += " (no eyeball to belong to)";
        continue;
      }
      // The same gaze rotation as its eyeball.
      for (const ScenePart& q : s.parts)
        if (q.model == ShadingModel::Sclera && q.eye == p.eye) p.transform = q.transform;
    }
    // Teeth and gums: one dentition, split into teeth and arches, a cylinder per arch
    // (render/core/teeth_fit.h). The teeth get the generated layout beside their UVs (layoutUvs,
    // the shader's ET_ATTR_PART_DATA); the gums find their arch by height.
    std::vector<std::shared_ptr<const MeshData>> meshes;
    std::vector<const MeshData*> teethMeshes, gumMeshes;
    for (const ScenePart& p : s.parts)
      if (p.model == ShadingModel::Teeth && p.mesh) meshes.push_back(p.mesh), teethMeshes.push_back(p.mesh.get());
    for (const ScenePart& p : s.parts)
      if (p.model == ShadingModel::Gums && p.mesh) meshes.push_back(p.mesh), gumMeshes.push_back(p.mesh.get());
    size_t teethVertices = 0;
    for (const MeshData* m : teethMeshes) teethVertices += m->positions.size();
    if (teethVertices >= 20 && meshes != c.dentitionMeshes) {
      DentitionFit fit = fitDentition(teethMeshes, gumMeshes);
      c.fittedTeeth.clear();
      for (size_t k = 0; k < teethMeshes.size(); ++k) {
        auto m = std::make_shared<MeshData>(*teethMeshes[k]);
        m->layoutUvs = fit.uvs[k];
        if (m->uvs.empty()) m->uvs = fit.uvs[k];  // the GPU mesh wants UVs; nothing to bake in then
        c.fittedTeeth.push_back(m);
      }
      fit.uvs.clear();
      SceneDentition den;
      for (int k = 0; k < 2; ++k) {
        den.cylinderPoint[k] = glm::vec3(fit.cylinders[k].point);
        den.cylinderAxis[k] = glm::vec3(fit.cylinders[k].axis);
      }
      den.archY = glm::vec3(float(fit.lowest), float(fit.occlusal), float(fit.highest));
      den.fit = fit;
      den.proceduralUv = false;
      den.teethUv = true;
      c.dentition = den;
      c.dentitionMeshes = meshes;
    }
    if (teethVertices >= 20) {
      s.dentitions.push_back(c.dentition);
      size_t k = 0;
      for (ScenePart& p : s.parts) {
        if (p.model == ShadingModel::Teeth && p.mesh) p.mesh = c.fittedTeeth[k++];
        // Tongue parts shade with teeth.frag too (the lower arch's cylinder, spec 1.2.4).
        if (p.model == ShadingModel::Teeth || p.model == ShadingModel::Gums || p.model == ShadingModel::Tongue)
          p.dentition = 0;
      }
    } else {
      for (ScenePart& p : s.parts)
        if (p.model == ShadingModel::Teeth || p.model == ShadingModel::Gums) {
          p.model = ShadingModel::Generic;
          p.modelSource += " (no teeth to fit a cylinder to)";
        }
    }
  }
  if (!partBounds(s, ShadingModel::Skin, s.boundsMin, s.boundsMax)) s.boundsMin = s.boundsMax = glm::vec3(0.0f);
  s.extentMin = glm::vec3(1e30f);
  s.extentMax = glm::vec3(-1e30f);
  for (const ScenePart& p : s.parts) {
    if (!p.visible || !p.mesh || shadingModelInfo(p.model).blend == BlendMode::None) continue;
    for (const glm::vec3& v : p.mesh->positions) {
      const glm::vec3 w = transformPoint(p.transform, v);
      s.extentMin = glm::min(s.extentMin, w);
      s.extentMax = glm::max(s.extentMax, w);
    }
  }
  if (!(s.extentMin.x <= s.extentMax.x)) s.extentMin = s.extentMax = glm::vec3(0.0f);
  attachBakedMaps(look, s);
  // An eye is shaded as one (eye.frag draws the analytic iris from its sclera, iris and cornea
  // parts): every part of an eye takes the eye's iris map.
  for (ScenePart& p : s.parts) {
    if (p.eye < 0 || !findTextureSlot(p.model, "normal_iris") || p.textures.count("normal_iris")) continue;
    for (const ScenePart& q : s.parts)
      if (&q != &p && q.eye == p.eye && q.textures.count("normal_iris")) {
        p.textures["normal_iris"] = q.textures.at("normal_iris");
        break;
      }
  }
  c.scene = std::move(s);
  c.sceneKey = key;
  c.hasScene = true;
  return c.scene;
}

namespace {

void addGeneratedEyes(const Look& look, const glm::mat4& head, SceneBuilder::Cache& c, SceneParts& s) {
  const EyeGeometry g = EyeGeometry::fromLook(look);
  if (!c.eyeball || std::memcmp(&g, &c.eyeGeometry, sizeof g) != 0) {
    c.eyeGeometry = g;
    c.eyeball = std::make_shared<MeshData>(makeEyeballMesh(g));
  }
  const float halfIpd = 0.5f * look.f(P::eye_interpupillary_distance);
  struct Side { const char* name; float x, yaw, pitch; bool mirror; };
  // The subject's right eye is on image left (-x) for a camera in front of the face.
  const Side sides[2] = {{"eye_right", -halfIpd, look.f(P::eye_right_yaw), look.f(P::eye_right_pitch), false},
                         {"eye_left", +halfIpd, look.f(P::eye_left_yaw), look.f(P::eye_left_pitch), true}};
  for (const Side& side : sides) {
    glm::mat4 m = glm::translate(head, glm::vec3(side.x, 0, 0)) * gaze(side.yaw, side.pitch);
    // Mirror the left eye so its texture's nasal side faces the nose (vessel layout is not symmetric).
    if (side.mirror) m = glm::scale(m, glm::vec3(-1, 1, 1));
    ScenePart p;
    p.name = side.name;
    p.model = ShadingModel::Sclera;
    p.modelSource = "generator";
    p.mesh = c.eyeball;
    p.transform = m;
    p.eye = int(s.eyes.size());
    s.eyes.push_back(makeEye(g, m, !side.mirror, false));
    s.parts.push_back(p);
  }
}

}  // namespace

}  // namespace eyetooth
