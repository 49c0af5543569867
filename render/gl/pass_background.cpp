#include "render/gl/pass_background.h"

#include <glm/gtc/type_ptr.hpp>

#include "render/core/camera.h"
#include "render/gl/environment_gpu.h"
#include "render/gl/frame_targets.h"
#include "render/gl/gl_objects.h"
#include "render/core/params.h"
#include "render/gl/shader_program.h"

namespace eyetooth {

void runBackgroundPass(ShaderLibrary& shaders, const Camera& camera, const Look& look, const EnvironmentGpu* env,
                       FrameTargets& t) {
  t.backgroundFbo.bind(t.width, t.height);  // linear only: the AOV targets keep their cleared background
  ShaderProgram& prog = shaders.get({"post_fullscreen.vert", "env_background.frag", {"ET_FULLSCREEN_FAR"}});
  glUseProgram(prog.id());
  if (env && env->valid()) {
    prog.uploadLook(look);
    env->bind(prog);
  } else {  // no environment textures: the shader must not sample them
    Look colourOnly = look;
    colourOnly.setI(P::env_enabled, 0);
    prog.uploadLook(colourOnly);
  }
  const glm::mat4 viewProj = camera.projection(float(t.width) / float(t.height)) * camera.view();
  const glm::mat4 inv = glm::inverse(viewProj);
  glUniformMatrix4fv(prog.uniform("u_invViewProj"), 1, GL_FALSE, glm::value_ptr(inv));
  // The triangle lies at depth 1 (ET_FULLSCREEN_FAR): it lands exactly where nothing was drawn,
  // and the early depth test spares the covered pixels the shader.
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  drawFullscreenTriangle();
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
  glDisable(GL_DEPTH_TEST);
}

}  // namespace eyetooth
