#include "render/renderer.h"

#include <cmath>
#include <stdexcept>

#include "render/camera.h"
#include "render/params.h"
#include "render/pass_surface.h"
#include "render/pass_tonemap.h"
#include "render/shader_program.h"

namespace eyetooth {

Renderer::Renderer(ShaderLibrary& shaders) : shaders_(shaders) {}
Renderer::~Renderer() = default;

void Renderer::render(const Look& look, int width, int height) {
  if (width < 1 || height < 1 || width > kMaxImageDim || height > kMaxImageDim)
    throw std::runtime_error("image size " + std::to_string(width) + "x" + std::to_string(height) +
                             " is outside 1.." + std::to_string(kMaxImageDim));
  targets_.ensure(width, height);
  const Camera camera = Camera::fromLook(look);
  const Scene scene = assets_.build(look);
  runSurfacePass(shaders_, scene, camera, look, targets_);
  runTonemapPass(shaders_, look, targets_);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

namespace {

Image readTexture(const Texture2D& tex, GLenum type) {
  const int w = tex.width(), h = tex.height();
  Image img(w, h, 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  if (type == GL_FLOAT) {
    glGetTextureImage(tex.id(), 0, GL_RGBA, GL_FLOAT, GLsizei(img.pixels.size() * sizeof(float)),
                      img.pixels.data());
  } else {
    std::vector<unsigned char> bytes(size_t(w) * h * 4);
    glGetTextureImage(tex.id(), 0, GL_RGBA, GL_UNSIGNED_BYTE, GLsizei(bytes.size()), bytes.data());
    for (size_t i = 0; i < bytes.size(); ++i) img.pixels[i] = bytes[i] / 255.0f;
  }
  // GL rows start at the bottom; Image rows start at the top.
  const size_t row = size_t(w) * 4;
  for (int y = 0; y < h / 2; ++y)
    std::swap_ranges(img.pixels.begin() + y * row, img.pixels.begin() + (y + 1) * row,
                     img.pixels.begin() + (h - 1 - y) * row);
  return img;
}

}  // namespace

Image Renderer::readLinear(const Look& look) const {
  Image img = readTexture(targets_.linear, GL_FLOAT);
  const float scale = std::exp2(look.f(P::post_exposure));
  for (size_t i = 0; i < img.pixels.size(); ++i) {
    float& x = img.pixels[i];
    if (!std::isfinite(x)) x = 0.0f;
    if (i % 4 != 3) x *= scale;
  }
  return img;
}

Image Renderer::readDisplay() const { return readTexture(targets_.display, GL_UNSIGNED_BYTE); }

}  // namespace eyetooth
