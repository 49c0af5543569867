#include "render/gl/pass_shadow_mask.h"

#include <algorithm>
#include <limits>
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

bool runShadowMaskPass(ShaderLibrary& shaders, const Scene& scene, const Camera& camera, const Look& look,
                       FrameTargets& t, size_t trianglesPerCall, ShadowMaskCursor* cursor) {
  ShadowMaskCursor whole;
  ShadowMaskCursor& at = cursor ? *cursor : whole;
  size_t budget = cursor && trianglesPerCall > 0 ? trianglesPerCall : std::numeric_limits<size_t>::max();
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
  if (!at.started) {
    const GLuint clearMask[4] = {0, 0, 0, 0};  // distance 0: no surface, never matched
    glClearNamedFramebufferuiv(t.shadowMaskFbo.id(), GL_COLOR, 0, clearMask);
    const float clearDepth = 1.0f;
    glClearNamedFramebufferfv(t.shadowMaskFbo.id(), GL_DEPTH, 0, &clearDepth);
    at = ShadowMaskCursor();
    at.started = true;
  }
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);
  glUseProgram(prog.id());
  prog.uploadLook(look);
  const glm::mat4 viewProj = camera.projection(float(t.width) / float(t.height)) * camera.view();
  glUniformMatrix4fv(prog.uniform("u_viewProj"), 1, GL_FALSE, glm::value_ptr(viewProj));
  glUniform3fv(prog.uniform("u_cameraPos"), 1, glm::value_ptr(camera.position));
  scene.shadows->bind(prog);
  bool done = true;
  for (; at.object < scene.objects.size(); ++at.object, at.triangle = 0) {
    const SceneObject& o = scene.objects[at.object];
    if (!readsShadowMask(o)) continue;
    if (budget == 0) {
      done = false;
      break;
    }
    bindObjectTransform(prog, o);
    const bool preview = scene.drawsPreview(o);
    const size_t n = o.mesh->triangleCount(preview);
    const size_t take = std::min(n - std::min(at.triangle, n), budget);
    o.mesh->drawTriangles(at.triangle, take, preview);
    at.triangle += take;
    budget -= take;
    if (at.triangle < n) {
      done = false;
      break;
    }
  }
  glFrontFace(GL_CCW);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
  return done;
}

}  // namespace eyetooth
