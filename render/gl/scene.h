// What is drawn this frame: the parts of render/core/scene_parts.h as GPU meshes
// with their shaders, textures, blend modes and per-part shading data. Meshes and
// textures are uploaded once and kept while the parts keep their CPU data.
#pragma once
#include <cstdint>
#include <glm/glm.hpp>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "render/core/background_job.h"
#include "render/core/part_geometry.h"
#include "render/core/scene_parts.h"
#include "render/gl/gl_objects.h"
#include "render/gl/mesh.h"

namespace eyetooth {

class EnvironmentGpu;
class ShadowMaps;
class Look;

struct TextureBinding {
  int unit;     // ET_TEX_*
  GLuint texture;
  TextureFilter filter = TextureFilter::Look;  // the slot's (TextureSlot::filter)
};

struct SceneObject {
  const GpuMesh* mesh = nullptr;
  glm::mat4 model{1.0f};
  int material = 0;                           // ET_MATERIAL_*
  std::string fragmentShader = "surface.frag";
  std::vector<TextureBinding> textures;
  std::string group = "surface";              // look group of surface.frag's constants (diffuse_albedo, ...)
  BlendMode blend = BlendMode::Opaque;
  const SceneEye* eye = nullptr;              // eye.frag: the eye's frame (also marks the stencil)
  bool overEyesOnly = false;                  // an overlay applied only over eyeball pixels
  const SceneDentition* dentition = nullptr;  // teeth.frag: the arch cylinders
  glm::vec4 uvRect{0, 0, 1, 1};               // the part's UV bounds (min u, min v, max u, max v)
  const OcclusionRim* rim = nullptr;          // eye_occlusion.frag: the shell's open rim (object space)
  bool twoSided = false;                      // cards and films seen from either side: no back-face culling
  bool castsShadow = true;                    // drawn into the shadow maps (render/gl/pass_shadow.h)
  // Its preview triangles may stand in for it (Scene::previewGeometry): skin and generic parts
  // only, by the model it is drawn with (a part a preset makes teeth never uses one).
  bool previewable = false;
};

class ShaderProgram;
// Object o's transform on `prog` (u_model, u_modelInverse, u_normalMatrix: surface.vert and the
// material shaders) and its face culling: back faces culled unless two-sided, the winding flipped
// for a mirrored transform (the left eye). The surface pass and skin's shadow mask draw alike.
void bindObjectTransform(ShaderProgram& prog, const SceneObject& o);

struct Scene {
  std::vector<SceneObject> objects;
  glm::vec3 faceFront{0, 0, 1};  // n_f of spec 1.2.4: the direction out of the front of the face (world)
  float pupilDiameterMm = 4.0f;  // set by the renderer from its pupil state
  // Where the adapting light is measured (the corneal apices), world space.
  std::vector<glm::vec3> pupilProbes;
  // The environment light, bound for every material program by the surface pass (null: none).
  const EnvironmentGpu* environment = nullptr;
  // The shadow maps, bound for every material program by the surface pass (null: unshadowed).
  const ShadowMaps* shadows = nullptr;
  // Skin's shadow mask of this frame (render/gl/pass_shadow_mask.h), read by the skin programs
  // (their ET_SHADOW_MASK variant) instead of filtering the maps per pixel (null: per pixel).
  const Texture2D* shadowMask = nullptr;
  // The surface pass and skin's shadow mask draw big meshes' preview triangles (GpuMesh::draw's
  // `preview`; the editor's interaction frames: Renderer::setPreviewGeometry). Shadow maps never.
  bool previewGeometry = false;
  const SceneParts* parts = nullptr;  // the CPU description the objects came from
  // Whether object o is drawn by its preview triangles this frame (GpuMesh::draw's `preview`).
  bool drawsPreview(const SceneObject& o) const { return previewGeometry && o.previewable; }
};

// A texture's mip levels converted to the format they are uploaded in (CPU work, any thread):
// RGBA8 when the image holds 8-bit codes, else RGBA16F; each level's rows bottom-up (GL's order).
// The editor prepares its textures on workers so that only the GL copies run on the UI thread.
struct PreparedTexture {
  bool bytes = false;
  int width = 0, height = 0;
  std::vector<std::vector<uint8_t>> levels;  // RGBA8 codes or half bits, level 0 first
  std::string warning;                       // a texture file that could not be read: why a checker stands in
};
PreparedTexture prepareTexture(const Image& img);
Texture2D uploadTexture(const PreparedTexture& t, GLenum wrapS);

class SceneAssets {
public:
  SceneAssets();
  ~SceneAssets();
  // Throws (MeshImportError, std::runtime_error) when the look's mesh cannot be loaded;
  // the previous scene's data stays valid then.
  // `takeTextures` false: a generated texture finished in the background stays waiting (the
  // steps of a frame after its first: the upload, ~30-70 ms for a 1024^2 map on llvmpipe, goes
  // to the next frame's first step instead of lengthening a band).
  // `waitForMissing` (background textures only): a texture the scene has none of yet (the first
  // iris, a part's file) is waited for; false: build() returns at once and complete() is false
  // until a later build() finds it done (its slot is left unbound meanwhile).
  Scene build(const Look& look, bool takeTextures = true, bool waitForMissing = true);
  // Whether the last build() bound every texture of the scene.
  bool complete() const { return complete_; }
  const SceneParts& parts() const { return *parts_; }  // after a successful build()
  // The builder's loaded file (SceneBuilder::hasAsset, adoptAsset): the editor imports on a worker.
  bool hasAsset(const std::string& key) const { return builder_.hasAsset(key); }
  void adoptAsset(LoadedSceneAsset loaded) { builder_.adoptAsset(std::move(loaded)); }
  LoadedSceneAsset loadedAsset() const { return builder_.loadedAsset(); }
  bool hasParts() const { return parts_ != nullptr; }
  // Generated eye textures made off the calling thread (the editor, issue 14): while the
  // iris or sclera of new parameters is made, the previous texture stays bound, and a
  // later build() picks the new one up. Off (default): made inline (CLI, tests, exports).
  // The parts' texture files (artists' maps, the head's baked ones) are read and prepared on a
  // worker too; a scene's first textures are waited for by build() unless it is told not to
  // (Renderer::prepareScene: the editor shows its last image, or "loading", meanwhile).
  void setBackgroundTextures(bool on) { backgroundTextures_ = on; }
  bool texturesPending() const { return irisJob_.pending() || scleraJob_.pending() || partTexturesJob_.pending(); }
  bool texturesReady() const { return irisJob_.ready() || scleraJob_.ready() || partTexturesJob_.ready(); }
  bool partTexturesPending() const { return partTexturesJob_.pending(); }
  // What reads a part's texture (default loadTextureOrChecker); called on the worker in the
  // background. Tests hold a load back with it.
  using TextureLoader = std::function<Image(const TextureRef&, std::string& warning)>;
  void setTextureLoader(TextureLoader loader) { loader_ = std::move(loader); }
  // How long a build() that does not wait for missing textures may spend uploading the ones the
  // worker read (above 0: at least one each build; the rest the next build; 0: none):
  // Renderer::prepareScene sets it, its parts and pupil queries set 0.
  void setUploadBudgetMs(double ms) { uploadBudgetMs_ = ms; }
  // Counts the generated textures uploaded so far: it changes whenever build() replaced the iris
  // or sclera texture (a frame in steps begins again then: Renderer::stepFrame).
  unsigned textureGeneration() const { return textureGeneration_; }
  // Warnings of loading textures (missing files: a checker was used), one line each.
  const std::vector<std::string>& textureWarnings() const { return textureWarnings_; }

private:
  struct GpuPart {
    std::shared_ptr<const MeshData> cpu;  // keeps the key alive
    GpuMesh gpu;                          // with the model's part data (render/core/part_geometry.h)
    glm::vec4 uvRect;
    OcclusionRim rim;                     // eye-occlusion shells
    bool used = false;
  };
  SceneBuilder builder_;
  const SceneParts* parts_ = nullptr;
  std::map<std::pair<const MeshData*, ShadingModel>, GpuPart> meshes_;  // by mesh and model (its part data)
  struct GpuTexture { Texture2D tex; std::string warning; };
  std::map<std::string, GpuTexture> textures_;  // by file path or embedded image address
  std::vector<std::string> textureWarnings_;
  std::string irisKey_, scleraKey_;
  Texture2D iris_, sclera_;
  unsigned textureGeneration_ = 0;
  bool backgroundTextures_ = false;
  bool complete_ = true;
  TextureLoader loader_ = loadTextureOrChecker;
  BackgroundJob<PreparedTexture> irisJob_, scleraJob_;
  // The parts' texture files missing from textures_, by key, read and prepared together.
  BackgroundJob<std::vector<std::pair<std::string, PreparedTexture>>> partTexturesJob_;
  std::vector<std::pair<std::string, PreparedTexture>> toUpload_;  // read, not yet uploaded
  double uploadBudgetMs_ = 1e30;
};

}  // namespace eyetooth
