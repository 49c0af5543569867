#include "render/gl/pass_accumulate.h"

#include "render/gl/shader_program.h"
#include "shaders/common_constants.h"

namespace eyetooth {

namespace {

double halton(int i, int base) {
  double f = 1.0, r = 0.0;
  for (; i > 0; i /= base) {
    f /= base;
    r += f * (i % base);
  }
  return r;
}

}  // namespace

glm::vec2 accumulationJitter(int k) {
  if (k <= 0) return glm::vec2(0.0f);
  return glm::vec2(float(halton(k, 2) - 0.5), float(halton(k, 3) - 0.5));
}

void AccumulatePass::add(ShaderLibrary& shaders, const Texture2D& frame, int sample) {
  const int w = frame.width(), h = frame.height();
  if (mean_.width() != w || mean_.height() != h) {
    mean_ = Texture2D(GL_RGBA16F, w, h);
    fbo_.attach({&mean_}, nullptr);
    sample = 0;
  }
  fbo_.bind(w, h);
  ShaderProgram& prog = shaders.get({"post_fullscreen.vert", "post_accumulate.frag", {}});
  glUseProgram(prog.id());
  glBindTextureUnit(ET_TEX_SOURCE, frame.id());
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_SCISSOR_TEST);
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  const float weight = 1.0f / float(sample + 1);
  glBlendColor(0.0f, 0.0f, 0.0f, weight);
  glBlendFunc(GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA);
  drawFullscreenTriangle();
  glDisable(GL_BLEND);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace eyetooth
