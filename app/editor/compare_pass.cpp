#include "app/editor/compare_pass.h"

#include <algorithm>

#include "render/gl/shader_program.h"
#include "shaders/common_constants.h"

namespace eyetooth::editor {

void ComparePass::run(ShaderLibrary& shaders, const Texture2D& a, const Texture2D& b, CompareMode mode, float split,
                      float gain) {
  const int w = a.width(), h = a.height();
  if (out_.width() != w || out_.height() != h) {
    out_ = Texture2D(GL_RGBA8, w, h);
    fbo_.attach({&out_}, nullptr);
  }
  fbo_.bind(w, h);
  ShaderProgram& prog = shaders.get({"post_fullscreen.vert", "post_compare.frag", {}});
  glUseProgram(prog.id());
  glBindTextureUnit(ET_TEX_SOURCE, a.id());
  glBindTextureUnit(ET_TEX_SOURCE + 1, b.id());
  glUniform1i(prog.uniform("u_a"), ET_TEX_SOURCE);
  glUniform1i(prog.uniform("u_b"), ET_TEX_SOURCE + 1);
  glUniform1i(prog.uniform("u_mode"), int(mode));
  glUniform1f(prog.uniform("u_split"), std::clamp(split, 0.0f, 1.0f));
  glUniform1f(prog.uniform("u_gain"), gain);
  drawFullscreenTriangle();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

Image ComparePass::read() const {
  const int w = out_.width(), h = out_.height();
  Image img(w, h, 4);
  std::vector<unsigned char> bytes(size_t(w) * h * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTextureImage(out_.id(), 0, GL_RGBA, GL_UNSIGNED_BYTE, GLsizei(bytes.size()), bytes.data());
  // GL rows start at the bottom.
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w * 4; ++x) img.pixels[size_t(y) * w * 4 + x] = bytes[size_t(h - 1 - y) * w * 4 + x] / 255.0f;
  return img;
}

}  // namespace eyetooth::editor
