#include "render/gl/pass_ao.h"

#include <glm/gtc/type_ptr.hpp>

#include "render/gl/frame_targets.h"
#include "render/gl/pass_timer.h"
#include "render/core/params.h"
#include "render/gl/shader_program.h"
#include "shaders/common_constants.h"

namespace eyetooth {

namespace {
constexpr int kAoResolutionHalf = 1;  // ao.resolution's options "full|half" (look_params.inc)
}  // namespace

void runAoPass(ShaderLibrary& shaders, const Look& look, const glm::mat4& projection, const glm::mat4& view,
               FrameTargets& t, PassTimer* timer, AoStage stage) {
  if (stage != AoStage::Blur && timer) timer->begin("ao");
  if (!look.b(P::ao_enabled)) {
    if (stage == AoStage::Blur) return;
    const float one[4] = {1, 1, 1, 1};
    glClearNamedFramebufferfv(t.aoFbo.id(), GL_COLOR, 0, one);
    return;
  }
  const glm::mat4 invProj = glm::inverse(projection);
  const int scale = look.i(P::ao_resolution) == kAoResolutionHalf ? 2 : 1;
  t.ensureAoScale(scale);
  if (stage != AoStage::Blur) {
    t.aoRawFbo.bind(t.aoRaw.width(), t.aoRaw.height());
    ShaderProgram& prog = shaders.get({"post_fullscreen.vert", "post_ao.frag", {}});
    glUseProgram(prog.id());
    prog.uploadLook(look);
    glUniformMatrix4fv(prog.uniform("u_projection"), 1, GL_FALSE, glm::value_ptr(projection));
    glUniformMatrix4fv(prog.uniform("u_invProjection"), 1, GL_FALSE, glm::value_ptr(invProj));
    glUniformMatrix4fv(prog.uniform("u_view"), 1, GL_FALSE, glm::value_ptr(view));
    glUniform1i(prog.uniform("u_aoScale"), scale);
    glBindTextureUnit(ET_TEX_DEPTH, t.depth.id());
    glBindTextureUnit(ET_TEX_NORMAL_MATERIAL, t.normalMaterial.id());
    drawFullscreenTriangle();
  }
  if (stage != AoStage::Estimate) {
    if (timer) timer->begin("blur");
    t.aoFbo.bind(t.width, t.height);
    ShaderProgram& prog = shaders.get({"post_fullscreen.vert", "post_ao_blur.frag", {}});
    glUseProgram(prog.id());
    prog.uploadLook(look);
    glUniformMatrix4fv(prog.uniform("u_invProjection"), 1, GL_FALSE, glm::value_ptr(invProj));
    glUniform1i(prog.uniform("u_aoScale"), scale);
    glBindTextureUnit(ET_TEX_SOURCE, t.aoRaw.id());
    glBindTextureUnit(ET_TEX_DEPTH, t.depth.id());
    glBindTextureUnit(ET_TEX_NORMAL_MATERIAL, t.normalMaterial.id());
    drawFullscreenTriangle();
  }
}

}  // namespace eyetooth
