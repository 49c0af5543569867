#include "render/gl/pass_tonemap.h"

#include "render/gl/frame_targets.h"
#include "render/core/params.h"
#include "render/gl/shader_program.h"
#include "shaders/common_constants.h"

namespace eyetooth {

void runTonemapPass(ShaderLibrary& shaders, const Look& look, FrameTargets& t) {
  t.displayFbo.bind(t.width, t.height);
  ShaderProgram& prog = shaders.get({"post_fullscreen.vert", "post_tonemap.frag", {}});
  glUseProgram(prog.id());
  prog.uploadLook(look);
  glBindTextureUnit(ET_TEX_SOURCE, t.composited.id());
  glUniform1i(prog.uniform("u_source"), ET_TEX_SOURCE);
  drawFullscreenTriangle();
}

}  // namespace eyetooth
