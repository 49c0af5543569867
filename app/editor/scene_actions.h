// The scene side of the editor: what the Parts and Blendshapes panels, the view
// buttons, picking in the viewport, opening a mesh and the action script do to the
// look, and what happens when a look's mesh cannot be loaded. GL-free: the viewport
// builds the scene (Renderer::sceneParts) and reports each build here, so CPU tests
// drive these with a SceneBuilder or a hand-made SceneParts.
#pragma once
#include <functional>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "app/editor/editor_state.h"
#include "render/core/background_job.h"
#include "render/core/scene_parts.h"

namespace eyetooth::editor {

// ".obj", ".gltf", ".glb"
const std::vector<std::string>& meshExtensions();
bool isMeshFile(const std::string& path);

// Loads a mesh into the current look: scene.mesh = its absolute path, one undo step; the
// face is framed (view "face") after the first successful build. Overrides of parts and
// weights of blendshapes the new mesh does not have are dropped then (not the defaults'). If the mesh cannot be loaded,
// sceneFailed() takes the edit back.
void openMesh(EditorState& s, const std::string& path);
// `eyetooth edit F.obj`: the same into a new, clean document (defaults otherwise).
void startWithMesh(EditorState& s, const std::string& path);

// Whether two looks build the same scene for all the editor can tell: equal but for the
// groups no part depends on (camera, lights, environment, post, ...). A camera drag then
// needs no second scene build per frame.
bool sameSceneInputs(const Look& a, const Look& b);

// The viewport reports every build of a changed look: a success (the parts, with the
// scene's and its textures' warnings) ...
void sceneBuilt(EditorState& s, const SceneParts& parts, const std::vector<std::string>& warnings);
// ... or a failure (one line): shown in the status line, and the look goes back to the
// last one that built: a preset just opened is not opened (the previous document comes
// back), an edit of scene.* is taken back (its undo step dropped when it changed nothing
// else). Without a previous scene (the first build), scene.* goes back to its defaults.
void sceneFailed(EditorState& s, const std::string& error);

// What syncScene builds with: the viewport's Renderer (viewport.cpp), or a SceneBuilder in tests.
struct SceneBuildHooks {
  std::function<bool(const std::string& key)> hasAsset;        // SceneBuilder::hasAsset
  std::function<void(LoadedSceneAsset)> adoptAsset;             // SceneBuilder::adoptAsset
  std::function<const SceneParts&(const Look&)> build;          // throws on a bad mesh
  std::function<std::vector<std::string>()> warnings;           // the build's, and its textures'
  // Runs on the worker: loadSceneAsset unless set (a test holds an import back with it).
  std::function<LoadedSceneAsset(const SceneAssetRequest&)> load;
};

// Once per frame, before the viewport renders: when the look's scene inputs changed, builds the
// scene and reports it (sceneBuilt, or sceneFailed, which takes the change back and builds
// again). A mesh file the builder has not loaded is imported on `imports`' worker first (issue
// 14: opening a mesh never freezes the window): meanwhile s.scene.loadingMesh names it and the
// viewport keeps its last image; a failed import is a failed build.
void syncScene(EditorState& s, BackgroundJob<LoadedSceneAsset>& imports, const SceneBuildHooks& hooks);

// Index of the part named `name` in the last built scene, or -1.
int findPart(const SceneState& sc, const std::string& name);
// The model a part gets without a preset override (the part mapping or its generator).
ShadingModel mappedModel(const SceneState& sc, const ScenePart& part);

// The Parts panel's edits, each one undo step. Choosing a part's mapped model removes the
// override; showing a part removes its visibility override (parts are shown by default).
void setPartModel(EditorState& s, const std::string& part, ShadingModel model);
void setPartVisible(EditorState& s, const std::string& part, bool visible);
// Isolate: hide every other part; again (on the isolated part) restores what was shown.
bool partIsolated(const EditorState& s, const std::string& part);
void toggleIsolate(EditorState& s, const std::string& part);
// A texture slot of the part's model; "" removes the override (back to the file's texture).
void setPartTexture(EditorState& s, const std::string& part, const std::string& slot, const std::string& path);
// Blendshape weights, clamped to [kMinBlendshapeWeight, kMaxBlendshapeWeight]; 0 removes the
// entry unless the defaults have one (a preset is read over the defaults).
void setBlendshapeWeight(Look& look, const std::string& name, float weight);
void resetBlendshapes(EditorState& s);  // back to the defaults' weights, one undo step

// Sets the camera to one of viewNames() for the viewport's aspect; "" or an error.
std::string frameView(EditorState& s, const std::string& view);

// Selection: by name ("" clears), or by a world-space ray from a click at `pixel` (the
// nearest visible part; a second click at the same place selects the part behind it).
void selectPart(EditorState& s, const std::string& name);
void pickPartAt(EditorState& s, glm::vec3 rayOrigin, glm::vec3 rayDir, glm::vec2 pixel);

}  // namespace eyetooth::editor
