// The scene as a list of parts, built from the look without GL: a part is a mesh
// (shared, blendshapes applied), a transform, a shading model with where it came
// from, visibility and texture slots, plus the per-part data its shading model needs
// (the eye it belongs to, the dentition frame of teeth and gums). Sources of parts:
// a loaded file (scene.mesh), the shipped ICT head (scene.model = head), or the
// generators (sphere, eyes, teeth). The GL renderer (render/gl/scene.h), the baker
// and the path tracer all draw from this.
#pragma once
#include <glm/glm.hpp>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "render/core/eye_fit.h"
#include "render/core/eye_model.h"
#include "render/core/mesh_data.h"
#include "render/core/mesh_import.h"
#include "render/core/shading_models.h"
#include "render/core/teeth_fit.h"

namespace eyetooth {

class Look;

// One eye of the scene: the eye-local frame of render/core/eye_model.h (origin at the
// eyeball centre, +z the optical axis, mm) placed in the world.
struct SceneEye {
  glm::mat4 eyeToWorld{1.0f};
  glm::mat4 worldToEye{1.0f};
  glm::vec4 geometry{0.0f};   // eye-local mm: apex z, limbus z, iris plane z, cap height (u_eyeGeometry)
  glm::vec4 shape{0.0f};      // mm: limbus radius, cornea apex radius R, sclera radius, 0 (u_eyeShape)
  glm::vec3 centre{0.0f};     // world
  glm::vec3 apex{0.0f};       // world: the corneal apex (where the pupil's adapting light is measured)
  float radius = 12.0f;       // fitted (loaded) or generated sclera radius, mm
  bool subjectRight = true;   // the subject's right eye (image left for a camera in front)
  bool fitted = false;        // from a loaded mesh (render/core/eye_fit.h) rather than generated
  EyeFit fit;                 // what the fit found (fitted eyes; the object space of the part, mm)
  bool geometryFromMesh = false;  // limbus, cornea and iris from the fit (eye.fit = mesh), else eye.*
  EyeGeometry model;          // the analytic eye in its frame (render/core/eye_model.h): the baker's cornea
};

// Teeth and gums: the spec's per-arch cylinders (1.2.4) in the part's object space and
// the crown layout the shader needs.
struct SceneDentition {
  glm::vec3 cylinderPoint[2] = {glm::vec3(0.0f), glm::vec3(0.0f)};  // [0] upper arch, [1] lower
  glm::vec3 cylinderAxis[2] = {glm::vec3(0, 1, 0), glm::vec3(0, 1, 0)};
  // Generated dentition: uv.x < 0.5 upper arch, uv.y crown height. Loaded teeth: the arch
  // and crown height come from object-space y: lower gum line, occlusal split, upper gum line.
  bool proceduralUv = true;
  // Loaded teeth carry the generated layout in their UVs (render/core/teeth_fit.h replaces them);
  // loaded gums keep their own UVs and find their arch by height (archY).
  bool teethUv = false;
  glm::vec3 archY{0.0f};      // loaded: (lowest teeth y, occlusal plane y, highest teeth y), object space
  DentitionFit fit;           // loaded teeth: what the fit found (uvs cleared)
};

struct ScenePart {
  std::string name;            // part name (mapping, presets' "parts", the editor)
  std::string materialName;    // the file's material name ("" for generated parts)
  ShadingModel model = ShadingModel::Generic;
  std::string modelSource;     // why this model: a synonym, a keyword, the preset, the generator
  std::shared_ptr<const MeshData> mesh;  // blendshapes applied; a new pointer whenever it changes
  glm::mat4 transform{1.0f};   // object -> world
  bool visible = true;
  std::map<std::string, TextureRef> textures;  // slot name -> texture (from the file or the preset)
  int eye = -1;                // index into SceneParts::eyes (sclera, iris, cornea parts)
  int dentition = -1;          // index into SceneParts::dentitions (teeth, gums)
  size_t triangles() const { return mesh ? mesh->indices.size() / 3 : 0; }
};

struct SceneParts {
  std::string source;          // "ICT-FaceKit head (assets/...)", a file path, "generated eyes and teeth", ...
  std::vector<ScenePart> parts;
  std::vector<SceneEye> eyes;
  std::vector<SceneDentition> dentitions;
  std::vector<std::string> blendshapes;  // the names the scene's meshes know
  glm::vec3 faceFront{0, 0, 1};          // n_f of spec 1.2.4 (world)
  glm::vec3 boundsMin{0.0f}, boundsMax{0.0f};  // the skin (what views frame), else every visible part; world
  glm::vec3 extentMin{0.0f}, extentMax{0.0f};  // every drawn part (what shadow maps cover); world
  std::string bakeNote;        // which baked maps fill the parts' slots (render/core/baked_maps.h), "" none
  std::string unitsNote;       // e.g. "units: centimetres, guessed from a 33.8-unit extent (scene.units)"
  std::vector<std::string> warnings;  // one line each: unknown blendshape or part names, missing textures, ...
};

// The shipped default head, resolved against the executable's install or source tree.
std::string defaultHeadPath();

// The file a look's scene loads: scene.mesh, or the shipped head for scene.model = head, with
// the import options scene.units, scene.subdivision and scene.blendshape_dir give, and the key
// SceneBuilder caches it under ("" and no path: the look loads no file).
struct SceneAssetRequest {
  std::string key, path;
  MeshImportOptions options;
  // Parts of more than kPreviewMinTriangles that map to skin or a generic surface get their
  // preview triangles (MeshData::previewIndices): the editor's import worker asks for them
  // (~150 ms for 500k triangles).
  bool previews = false;
};
SceneAssetRequest sceneAssetRequest(const Look& look);

// A loaded file as SceneBuilder keeps it: the import and one mesh per part (what blendshapes
// morph from).
struct LoadedSceneAsset {
  std::string key;
  std::shared_ptr<const ImportedAsset> asset;
  std::vector<std::shared_ptr<const MeshData>> baseMeshes;
};
// Imports the request's file: the slow part of a build (the ICT head ~0.1 s, a 1M-triangle OBJ
// ~0.5 s), GL-free and on any thread, so the editor runs it on a worker. Throws MeshImportError.
LoadedSceneAsset loadSceneAsset(const SceneAssetRequest& request);

// Builds the parts of a look; caches loaded files and generated meshes between calls
// (rebuilding only what the changed parameters touch). Throws MeshImportError (or
// std::runtime_error) when the look's mesh cannot be loaded: callers keep their
// previous scene then.
class SceneBuilder {
public:
  SceneBuilder();
  ~SceneBuilder();
  const SceneParts& build(const Look& look);
  // Whether the file of `key` (SceneAssetRequest::key) is the one loaded: a build of a look
  // with that key imports nothing.
  bool hasAsset(const std::string& key) const;
  // A file loaded elsewhere (loadSceneAsset on the editor's worker) becomes the loaded one: the
  // next build of a look with its key uses it instead of importing.
  void adoptAsset(LoadedSceneAsset loaded);
  // The loaded file as adoptAsset takes it (shared, nothing copied; an empty key: none), so that
  // another builder of the same file imports nothing (the editor's B view).
  LoadedSceneAsset loadedAsset() const;
  struct Cache;  // loaded file, blendshape state, generated meshes (scene_parts.cpp)

private:
  std::unique_ptr<Cache> cache_;
};

// World-space bounds of the parts with model m (any part when none has it); false if empty.
bool partBounds(const SceneParts& s, ShadingModel m, glm::vec3& lo, glm::vec3& hi);

}  // namespace eyetooth
