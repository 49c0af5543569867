// What is drawn this frame: meshes with transforms, material ids, shaders and
// textures, built from the look (scene.model). Meshes and generated textures
// are cached and rebuilt only when the parameters they depend on change.
#pragma once
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

#include "render/gl/gl_objects.h"
#include "render/gl/mesh.h"

namespace eyetooth {

class EnvironmentGpu;
class Look;

struct TextureBinding {
  int unit;     // ET_TEX_*
  GLuint texture;
};

struct SceneObject {
  const GpuMesh* mesh = nullptr;
  glm::mat4 model{1.0f};
  int material = 0;                           // ET_MATERIAL_*
  std::string fragmentShader = "surface.frag";
  std::vector<TextureBinding> textures;
};

struct Scene {
  std::vector<SceneObject> objects;
  glm::vec3 faceFront{0, 0, 1};  // n_f of spec 1.2.4: the direction out of the front of the face (world)
  glm::vec4 eyeGeometry{0.0f};   // eye-local mm: apex z, limbus z, iris plane z, cap height
  float pupilDiameterMm = 4.0f;  // set by the renderer from its pupil state
  // The cylinders fitted to the upper [0] and lower [1] teeth (spec 1.2.4), in the teeth's object space.
  glm::vec3 cylinderPoint[2] = {glm::vec3(0.0f), glm::vec3(0.0f)};
  glm::vec3 cylinderAxis[2] = {glm::vec3(0, 1, 0), glm::vec3(0, 1, 0)};
  // Eye-local points where the adapting light is measured (the corneal apices), world space.
  std::vector<glm::vec3> pupilProbes;
  // The environment light, bound for every material program by the surface pass (null: none).
  const EnvironmentGpu* environment = nullptr;
};

class SceneAssets {
public:
  SceneAssets();
  ~SceneAssets();
  Scene build(const Look& look);

private:
  struct EyeAssets;
  struct TeethAssets;
  void addEyes(const Look& look, const glm::mat4& head, Scene& scene);
  void addTeeth(const Look& look, const glm::mat4& head, Scene& scene);
  std::unique_ptr<GpuMesh> sphere_;
  std::unique_ptr<EyeAssets> eye_;
  std::unique_ptr<TeethAssets> teeth_;
};

}  // namespace eyetooth
