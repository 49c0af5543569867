#include "render/gl/pass_surface.h"

#include <glm/gtc/type_ptr.hpp>

#include "render/core/camera.h"
#include "render/gl/environment_gpu.h"
#include "render/gl/frame_targets.h"
#include "render/core/params.h"
#include "render/gl/scene.h"
#include "render/gl/shader_program.h"
#include "shaders/common_constants.h"

namespace eyetooth {

void runSurfacePass(ShaderLibrary& shaders, const Scene& scene, const Camera& camera, const Look& look,
                    FrameTargets& t) {
  t.surfaceFbo.bind(t.width, t.height);
  const glm::vec3 bg = look.v3(P::background_color);
  const float clearColor[4] = {bg.r, bg.g, bg.b, 0.0f};  // alpha 0: background
  const float clearDepth = 1.0f;
  const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  glClearNamedFramebufferfv(t.surfaceFbo.id(), GL_COLOR, 0, clearColor);
  for (int i = 1; i <= 3; ++i) glClearNamedFramebufferfv(t.surfaceFbo.id(), GL_COLOR, i, zero);
  glClearNamedFramebufferfv(t.surfaceFbo.id(), GL_DEPTH, 0, &clearDepth);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glDisable(GL_BLEND);

  const glm::mat4 viewProj = camera.projection(float(t.width) / float(t.height)) * camera.view();
  ShaderProgram* current = nullptr;
  for (const SceneObject& o : scene.objects) {
    ShaderProgram& prog = shaders.get({"surface.vert", o.fragmentShader, {}});
    if (&prog != current) {
      current = &prog;
      glUseProgram(prog.id());
      prog.uploadLook(look);
      glUniformMatrix4fv(prog.uniform("u_viewProj"), 1, GL_FALSE, glm::value_ptr(viewProj));
      glUniform3fv(prog.uniform("u_cameraPos"), 1, glm::value_ptr(camera.position));
      glUniform3fv(prog.uniform("u_faceFront"), 1, glm::value_ptr(scene.faceFront));
      glUniform4fv(prog.uniform("u_eyeGeometry"), 1, glm::value_ptr(scene.eyeGeometry));
      glUniform1f(prog.uniform("u_pupilDiameter"), scene.pupilDiameterMm);
      glUniform3fv(prog.uniform("u_cylinderPoint"), 2, glm::value_ptr(scene.cylinderPoint[0]));
      glUniform3fv(prog.uniform("u_cylinderAxis"), 2, glm::value_ptr(scene.cylinderAxis[0]));
      if (scene.environment) scene.environment->bind(prog);
    }
    // Mirrored transforms (the left eye) flip the winding.
    const bool mirrored = glm::determinant(glm::mat3(o.model)) < 0.0f;
    glFrontFace(mirrored ? GL_CW : GL_CCW);
    const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(o.model)));
    const glm::mat4 modelInverse = glm::inverse(o.model);
    glUniformMatrix4fv(prog.uniform("u_model"), 1, GL_FALSE, glm::value_ptr(o.model));
    glUniformMatrix4fv(prog.uniform("u_modelInverse"), 1, GL_FALSE, glm::value_ptr(modelInverse));
    glUniformMatrix3fv(prog.uniform("u_normalMatrix"), 1, GL_FALSE, glm::value_ptr(normalMatrix));
    glUniform1i(prog.uniform("u_material"), o.material);
    int normalMaps = 0;  // bit i: hybrid normal map ET_TEX_NORMAL_DIFFUSE_R + i bound (common_hybrid_normals.glsl)
    for (const TextureBinding& b : o.textures) {
      glBindTextureUnit(GLuint(b.unit), b.texture);
      if (b.unit >= ET_TEX_NORMAL_DIFFUSE_R && b.unit <= ET_TEX_NORMAL_SPECULAR)
        normalMaps |= 1 << (b.unit - ET_TEX_NORMAL_DIFFUSE_R);
    }
    glUniform1i(prog.uniform("u_normalMapMask"), normalMaps);
    o.mesh->draw();
  }
  glFrontFace(GL_CCW);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
}

}  // namespace eyetooth
