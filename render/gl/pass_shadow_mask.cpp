#include "render/gl/pass_shadow_mask.h"

#include <algorithm>
#include <glm/gtc/type_ptr.hpp>
#include <string>
#include <vector>

#include "render/core/camera.h"
#include "render/core/params.h"
#include "render/gl/frame_targets.h"
#include "render/gl/pass_shadow.h"
#include "render/gl/scene.h"
#include "render/gl/shader_program.h"

namespace eyetooth {

namespace {
constexpr int kSkinResolutionHalf = 1;  // shadow.skin_resolution's options "full|half" (look_params.inc)
}  // namespace

bool readsShadowMask(const SceneObject& o) { return o.blend == BlendMode::Opaque && o.fragmentShader == "skin.frag"; }

bool shadowMaskWanted(const Scene& scene, const Look& look) {
  return look.i(P::shadow_skin_resolution) == kSkinResolutionHalf && scene.shadows &&
         scene.shadows->activeMask() != 0 &&
         std::any_of(scene.objects.begin(), scene.objects.end(), readsShadowMask);
}

void runShadowMaskPass(ShaderLibrary& shaders, const Scene& scene, const Camera& camera, const Look& look,
                       FrameTargets& t) {
  // The skin programs' variant of shadow maps and quality; at full quality the mask's own number
  // of filter taps (common_shadow.glsl ET_SHADOW_MASK_TEXELS). First: a compile error throws
  // before any state changes.
  std::vector<std::string> defines = shadowProgramDefines(scene.shadows, look);
  if (look.i(P::shadow_quality) != 1) defines.push_back("ET_SHADOW_MASK_TEXELS");
  ShaderProgram& prog = shaders.get({"surface.vert", "shadow_mask.frag", defines});
  t.ensureShadowMask();
  glBindFramebuffer(GL_FRAMEBUFFER, t.shadowMaskFbo.id());
  glDisable(GL_SCISSOR_TEST);
  // Half the frame's size exactly (also for odd sizes): texel centres at the full size's
  // (2i + 1, 2j + 1). At an odd size the last column's (row's) centre lies on the viewport's
  // right (top) edge, which rasterization excludes: it stays cleared, and the pixels beside it
  // take the texels before it (beginShadowsFromMask's weights).
  glViewportIndexedf(0, 0.0f, 0.0f, 0.5f * float(t.width), 0.5f * float(t.height));
  const GLuint clearMask[4] = {0, 0, 0, 0};  // distance 0: no surface, never matched
  glClearNamedFramebufferuiv(t.shadowMaskFbo.id(), GL_COLOR, 0, clearMask);
  const float clearDepth = 1.0f;
  glClearNamedFramebufferfv(t.shadowMaskFbo.id(), GL_DEPTH, 0, &clearDepth);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);
  glUseProgram(prog.id());
  prog.uploadLook(look);
  const glm::mat4 viewProj = camera.projection(float(t.width) / float(t.height)) * camera.view();
  glUniformMatrix4fv(prog.uniform("u_viewProj"), 1, GL_FALSE, glm::value_ptr(viewProj));
  glUniform3fv(prog.uniform("u_cameraPos"), 1, glm::value_ptr(camera.position));
  scene.shadows->bind(prog);
  for (const SceneObject& o : scene.objects) {
    if (!readsShadowMask(o)) continue;
    bindObjectTransform(prog, o);
    o.mesh->draw();
  }
  glFrontFace(GL_CCW);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
}

}  // namespace eyetooth
