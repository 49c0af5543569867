// What is drawn this frame: meshes with transforms and material ids, built
// from the look (scene.model). Meshes are generated once and cached.
#pragma once
#include <glm/glm.hpp>
#include <memory>
#include <vector>

#include "render/mesh.h"

namespace eyetooth {

class Look;

struct SceneObject {
  const GpuMesh* mesh = nullptr;
  glm::mat4 model{1.0f};
  int material = 0;  // ET_MATERIAL_*
};

struct Scene {
  std::vector<SceneObject> objects;
};

class SceneAssets {
public:
  Scene build(const Look& look);

private:
  std::unique_ptr<GpuMesh> sphere_;
};

}  // namespace eyetooth
