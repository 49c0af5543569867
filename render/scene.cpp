#include "render/scene.h"

#include <glm/gtc/matrix_transform.hpp>

#include "render/params.h"
#include "shaders/common_constants.h"

namespace eyetooth {

Scene SceneAssets::build(const Look& look) {
  Scene scene;
  const glm::mat4 turn =
      glm::rotate(glm::mat4(1.0f), glm::radians(look.f(P::scene_rotation_y)), glm::vec3(0, 1, 0));
  // scene.model has one option so far: the unit reference sphere.
  if (!sphere_) sphere_ = std::make_unique<GpuMesh>(makeUvSphere(1.0f, 256, 128));
  scene.objects.push_back({sphere_.get(), turn, ET_MATERIAL_SURFACE});
  return scene;
}

}  // namespace eyetooth
