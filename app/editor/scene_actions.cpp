#include "app/editor/scene_actions.h"

#include <algorithm>
#include <filesystem>
#include <glm/glm.hpp>

#include "app/editor/editor_actions.h"
#include "app/editor/file_browser.h"
#include "render/core/framing.h"
#include "render/core/part_mapping.h"
#include "render/core/scene_pick.h"

namespace fs = std::filesystem;

namespace eyetooth::editor {

namespace {

constexpr float kSamePlacePixels = 3.0f;  // a click this close to the last pick cycles through the hits

void eraseIfEmpty(Look& l, const std::string& part) {
  auto it = l.parts.find(part);
  if (it != l.parts.end() && it->second.empty()) l.parts.erase(it);
}

std::string absolutePath(const std::string& path) {
  std::error_code ec;
  const fs::path p = fs::absolute(path, ec);
  return (ec ? fs::path(path) : p).lexically_normal().string();
}

void computeBounds(SceneState& sc) {
  sc.boundsMin.assign(sc.parts.parts.size(), glm::vec3(0.0f));
  sc.boundsMax.assign(sc.parts.parts.size(), glm::vec3(0.0f));
  for (size_t i = 0; i < sc.parts.parts.size(); ++i) {
    const ScenePart& p = sc.parts.parts[i];
    if (!p.mesh || p.mesh->positions.empty()) continue;
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const glm::vec3& v : p.mesh->positions) {
      const glm::vec3 w = glm::vec3(p.transform * glm::vec4(v, 1.0f));
      lo = glm::min(lo, w);
      hi = glm::max(hi, w);
    }
    sc.boundsMin[i] = lo;
    sc.boundsMax[i] = hi;
  }
}

// After a mesh was opened: drop what belonged to the previous mesh, frame the face.
void finishOpening(EditorState& s) {
  SceneState& sc = s.scene;
  Look l = s.doc.look();
  for (auto it = l.parts.begin(); it != l.parts.end();)
    it = findPart(sc, it->first) < 0 ? l.parts.erase(it) : std::next(it);
  // Weights of the defaults stay: a preset cannot remove them (it is read over the defaults).
  const Look defaults;
  for (auto it = l.blendshapes.begin(); it != l.blendshapes.end();) {
    const bool known = std::find(sc.parts.blendshapes.begin(), sc.parts.blendshapes.end(), it->first) !=
                       sc.parts.blendshapes.end();
    it = known || defaults.blendshapes.count(it->first) ? std::next(it) : l.blendshapes.erase(it);
  }
  applyView(sc.parts, "face", sc.aspect, l);
  if (sc.frameAmends) s.doc.amend(l, sc.frameKeepsClean);
  else s.doc.applyLook(l);  // the same mesh again: the framing is a step of its own
  size_t triangles = 0;
  for (const ScenePart& p : sc.parts.parts) triangles += p.triangles();
  std::string msg = "opened " + sc.opening + ": " + std::to_string(sc.parts.parts.size()) + " parts, " +
                    std::to_string(triangles) + " triangles, " + std::to_string(sc.parts.blendshapes.size()) +
                    " blendshapes";
  if (!sc.parts.unitsNote.empty()) msg += "; " + sc.parts.unitsNote;
  showMessage(s, msg);
}

// Groups that only light, view or grade the scene: the parts never read them.
bool viewOnlyGroup(const std::string& g) {
  return g == "camera" || g == "post" || g == "ao" || g == "background" || g == "env" || g == "pupil" ||
         g.rfind("light", 0) == 0;
}

}  // namespace

bool sameSceneInputs(const Look& a, const Look& b) {
  if (a.baseDir != b.baseDir || a.parts != b.parts || a.blendshapes != b.blendshapes) return false;
  static const std::vector<P> ids = [] {
    std::vector<P> v;
    for (int i = 0; i < kParamCount; ++i)
      if (!viewOnlyGroup(paramTable()[i].group)) v.push_back(P(i));
    return v;
  }();
  for (P id : ids)
    if (a[id] != b[id]) return false;
  return true;
}

const std::vector<std::string>& meshExtensions() {
  static const std::vector<std::string> e = {".obj", ".gltf", ".glb"};
  return e;
}

bool isMeshFile(const std::string& path) { return hasExtension(path, meshExtensions()); }

void openMesh(EditorState& s, const std::string& path) {
  SceneState& sc = s.scene;
  Look l = s.doc.look();
  l[P::scene_mesh].path = absolutePath(path);
  sc.frameAmends = l != s.doc.look();
  s.doc.applyLook(l);
  sc.frameOnLoad = true;
  sc.frameKeepsClean = false;
  sc.opening = path;
  sc.selected.clear();
  sc.isolated.clear();
  sc.isolateRestore.clear();
  s.settings.lastDir = fs::path(absolutePath(path)).parent_path().string();
}

void startWithMesh(EditorState& s, const std::string& path) {
  SceneState& sc = s.scene;
  sc.fallback = s.doc;  // the defaults, if the mesh cannot be loaded
  Look l;
  l[P::scene_mesh].path = absolutePath(path);
  s.doc.reset(l);
  sc.frameOnLoad = true;
  sc.frameKeepsClean = true;
  sc.frameAmends = true;
  sc.opening = path;
  s.settings.lastDir = fs::path(absolutePath(path)).parent_path().string();
}

void sceneBuilt(EditorState& s, const SceneParts& parts, const std::vector<std::string>& warnings) {
  SceneState& sc = s.scene;
  sc.built = true;
  sc.parts = parts;
  sc.builtFrom = s.doc.look();
  sc.warnings = warnings;
  sc.error.clear();
  sc.fallback.reset();
  computeBounds(sc);
  for (const ScenePart& p : sc.parts.parts) {
    auto it = s.doc.look().parts.find(p.name);
    if (it == s.doc.look().parts.end() || it->second.model.empty()) sc.mapped[p.name] = p.model;
  }
  if (!sc.selected.empty() && findPart(sc, sc.selected) < 0) sc.selected.clear();
  if (sc.frameOnLoad) {
    sc.frameOnLoad = false;
    finishOpening(s);
  }
  sc.opening.clear();
}

void sceneFailed(EditorState& s, const std::string& error) {
  SceneState& sc = s.scene;
  sc.error = error;
  const std::string what = sc.opening.empty() ? "cannot load the scene" : "cannot open " + sc.opening;
  if (sc.fallback) {
    s.doc = *sc.fallback;
    sc.fallback.reset();
  } else {
    Look fixed = s.doc.look();
    const Look good = sc.built ? sc.builtFrom : Look();
    for (int i = 0; i < kParamCount; ++i)
      if (paramTable()[i].group == "scene") fixed[P(i)] = good[P(i)];
    s.doc.revertFailedEdit(fixed);
  }
  sc.frameOnLoad = false;
  sc.opening.clear();
  showMessage(s, what + ": " + error + " (the scene was kept)", true);
}

void syncScene(EditorState& s, BackgroundJob<LoadedSceneAsset>& imports, const SceneBuildHooks& h) {
  SceneState& sc = s.scene;
  // A failure takes the look back; the look it goes back to builds (the builder keeps its
  // cache on failure), but never try more than a few times.
  for (int attempt = 0; attempt < 3; ++attempt) {
    const Look& look = s.doc.look();
    if (sc.checkedAny && sameSceneInputs(sc.checked, look) && !sc.fallback && !sc.frameOnLoad) {
      sc.loadingMesh.clear();
      return;
    }
    SceneAssetRequest req = sceneAssetRequest(look);
    req.previews = true;  // a big mesh's interaction frames draw its preview (Renderer::setPreviewGeometry)
    if (!req.key.empty() && !h.hasAsset(req.key)) {
      auto load = h.load ? h.load : loadSceneAsset;
      imports.request(req.key, [load, req] { return load(req); });
      std::optional<LoadedSceneAsset> loaded = imports.take();  // the latest request's: `req`
      if (!loaded && imports.pending()) {
        sc.loadingMesh = req.path;  // the last image stays up
        return;
      }
      if (!loaded) {
        const std::string error = imports.error().empty() ? "the import failed" : imports.error();
        imports.cancel();  // the same file may be asked for again after a fix
        sc.loadingMesh.clear();
        sc.checked = look;
        sc.checkedAny = true;
        sceneFailed(s, error);
        continue;
      }
      h.adoptAsset(std::move(*loaded));
    }
    sc.loadingMesh.clear();
    sc.checked = look;
    sc.checkedAny = true;
    try {
      sceneBuilt(s, h.build(look), h.warnings ? h.warnings() : std::vector<std::string>{});
      return;
    } catch (const std::exception& e) {
      sceneFailed(s, e.what());
    }
  }
}

int findPart(const SceneState& sc, const std::string& name) {
  for (size_t i = 0; i < sc.parts.parts.size(); ++i)
    if (sc.parts.parts[i].name == name) return int(i);
  return -1;
}

ShadingModel mappedModel(const SceneState& sc, const ScenePart& part) {
  if (auto it = sc.mapped.find(part.name); it != sc.mapped.end()) return it->second;
  return mapPartName(part.materialName, part.name).model;
}

void setPartModel(EditorState& s, const std::string& part, ShadingModel model) {
  Look l = s.doc.look();
  PartOverride& o = l.parts[part];
  const int k = findPart(s.scene, part);
  if (k >= 0 && model == mappedModel(s.scene, s.scene.parts.parts[size_t(k)])) o.model.clear();
  else o.model = shadingModelInfo(model).name;
  eraseIfEmpty(l, part);
  s.doc.applyLook(l);
}

void setPartVisible(EditorState& s, const std::string& part, bool visible) {
  Look l = s.doc.look();
  l.parts[part].visible = visible ? -1 : 0;
  eraseIfEmpty(l, part);
  s.doc.applyLook(l);
}

bool partIsolated(const EditorState& s, const std::string& part) {
  const SceneState& sc = s.scene;
  if (part.empty() || sc.isolated != part || findPart(sc, part) < 0) return false;
  const auto& o = s.doc.look().parts;
  for (const ScenePart& p : sc.parts.parts) {
    auto it = o.find(p.name);
    const int v = it == o.end() ? -1 : it->second.visible;
    if ((p.name == part) != (v != 0)) return false;
  }
  return true;
}

void toggleIsolate(EditorState& s, const std::string& part) {
  SceneState& sc = s.scene;
  Look l = s.doc.look();
  if (partIsolated(s, part)) {
    for (const auto& [name, v] : sc.isolateRestore) {
      l.parts[name].visible = v;
      eraseIfEmpty(l, name);
    }
    sc.isolated.clear();
    sc.isolateRestore.clear();
  } else {
    // Switching the isolation to another part keeps what the first isolate saved.
    if (!partIsolated(s, sc.isolated)) {
      sc.isolateRestore.clear();
      for (const ScenePart& p : sc.parts.parts) {
        auto it = l.parts.find(p.name);
        sc.isolateRestore[p.name] = it == l.parts.end() ? -1 : it->second.visible;
      }
    }
    for (const ScenePart& p : sc.parts.parts) {
      PartOverride& o = l.parts[p.name];
      if (p.name != part) o.visible = 0;
      else if (o.visible == 0) o.visible = 1;
      eraseIfEmpty(l, p.name);
    }
    sc.isolated = part;
  }
  s.doc.applyLook(l);
}

void setPartTexture(EditorState& s, const std::string& part, const std::string& slot, const std::string& path) {
  Look l = s.doc.look();
  if (path.empty()) l.parts[part].textures.erase(slot);
  else l.parts[part].textures[slot] = path;
  eraseIfEmpty(l, part);
  s.doc.applyLook(l);
}

void setBlendshapeWeight(Look& look, const std::string& name, float weight) {
  weight = std::clamp(weight, kMinBlendshapeWeight, kMaxBlendshapeWeight);
  // A default's weight is stored even at 0: a preset without it would get the default back.
  if (weight == 0.0f && Look().blendshapes.count(name) == 0) look.blendshapes.erase(name);
  else look.blendshapes[name] = weight;
}

void resetBlendshapes(EditorState& s) {
  Look l = s.doc.look();
  l.blendshapes = Look().blendshapes;
  s.doc.applyLook(l);
}

std::string frameView(EditorState& s, const std::string& view) {
  if (!s.scene.built) return "no scene to frame yet";
  Look l = s.doc.look();
  if (auto e = applyView(s.scene.parts, view, s.scene.aspect, l); !e.empty()) return e;
  s.doc.applyLook(l);
  return "";
}

void selectPart(EditorState& s, const std::string& name) {
  s.scene.selected = name;
  s.scene.revealSelected = !name.empty();
}

void pickPartAt(EditorState& s, glm::vec3 rayOrigin, glm::vec3 rayDir, glm::vec2 pixel) {
  SceneState& sc = s.scene;
  const std::vector<PartHit> hits = pickParts(sc.parts, rayOrigin, rayDir);
  const bool samePlace = glm::length(pixel - sc.lastPick) <= kSamePlacePixels;
  sc.lastPick = pixel;
  if (hits.empty()) {
    selectPart(s, "");
    showMessage(s, "no part under the cursor");
    return;
  }
  size_t k = 0;
  if (samePlace)  // the part behind the selected one
    for (size_t i = 0; i < hits.size(); ++i)
      if (sc.parts.parts[size_t(hits[i].part)].name == sc.selected) k = (i + 1) % hits.size();
  const ScenePart& p = sc.parts.parts[size_t(hits[k].part)];
  selectPart(s, p.name);
  std::string msg = "selected " + p.name + " (" + shadingModelInfo(p.model).name + ")";
  if (hits.size() > 1) msg += "; click again for the part behind it (" + std::to_string(hits.size()) + " here)";
  showMessage(s, msg);
}

}  // namespace eyetooth::editor
