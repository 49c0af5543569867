#include "render/pass_surface.h"

#include <glm/gtc/type_ptr.hpp>

#include "render/camera.h"
#include "render/frame_targets.h"
#include "render/params.h"
#include "render/scene.h"
#include "render/shader_program.h"

namespace eyetooth {

void runSurfacePass(ShaderLibrary& shaders, const Scene& scene, const Camera& camera, const Look& look,
                    FrameTargets& t) {
  t.surfaceFbo.bind(t.width, t.height);
  const glm::vec3 bg = look.v3(P::background_color);
  const float clearColor[4] = {bg.r, bg.g, bg.b, 0.0f};  // alpha 0: background
  const float clearDepth = 1.0f;
  glClearNamedFramebufferfv(t.surfaceFbo.id(), GL_COLOR, 0, clearColor);
  glClearNamedFramebufferfv(t.surfaceFbo.id(), GL_DEPTH, 0, &clearDepth);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glDisable(GL_BLEND);

  ShaderProgram& prog = shaders.get({"surface.vert", "surface.frag", {}});
  glUseProgram(prog.id());
  prog.uploadLook(look);
  const glm::mat4 viewProj = camera.projection(float(t.width) / float(t.height)) * camera.view();
  glUniformMatrix4fv(prog.uniform("u_viewProj"), 1, GL_FALSE, glm::value_ptr(viewProj));
  glUniform3fv(prog.uniform("u_cameraPos"), 1, glm::value_ptr(camera.position));
  for (const SceneObject& o : scene.objects) {
    const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(o.model)));
    glUniformMatrix4fv(prog.uniform("u_model"), 1, GL_FALSE, glm::value_ptr(o.model));
    glUniformMatrix3fv(prog.uniform("u_normalMatrix"), 1, GL_FALSE, glm::value_ptr(normalMatrix));
    glUniform1i(prog.uniform("u_material"), o.material);
    o.mesh->draw();
  }
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
}

}  // namespace eyetooth
