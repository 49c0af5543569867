#include "render/gl/pass_composite.h"

#include "render/gl/frame_targets.h"
#include "render/core/params.h"
#include "render/gl/shader_program.h"
#include "shaders/common_constants.h"

namespace eyetooth {

void runCompositePass(ShaderLibrary& shaders, const Look& look, FrameTargets& t) {
  t.compositeFbo.bind(t.width, t.height);
  ShaderProgram& prog = shaders.get({"post_fullscreen.vert", "post_composite.frag", {}});
  glUseProgram(prog.id());
  prog.uploadLook(look);
  glBindTextureUnit(ET_TEX_SOURCE, t.linear.id());
  glBindTextureUnit(ET_TEX_AO, t.ao.id());
  glBindTextureUnit(ET_TEX_NORMAL_MATERIAL, t.normalMaterial.id());
  drawFullscreenTriangle();
}

}  // namespace eyetooth
