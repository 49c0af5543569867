// Small RAII owners for GL textures and framebuffers (DSA, GL 4.5).
#pragma once
#include <vector>

#include "render/gl/gl.h"

namespace eyetooth {

class Texture2D {
public:
  Texture2D() = default;
  Texture2D(GLenum internalFormat, int w, int h, int levels = 1);
  ~Texture2D();
  Texture2D(Texture2D&& o) noexcept { *this = std::move(o); }
  Texture2D& operator=(Texture2D&& o) noexcept;
  Texture2D(const Texture2D&) = delete;
  Texture2D& operator=(const Texture2D&) = delete;
  GLuint id() const { return id_; }
  int width() const { return w_; }
  int height() const { return h_; }
  GLenum format() const { return format_; }

private:
  GLuint id_ = 0;
  int w_ = 0, h_ = 0;
  GLenum format_ = 0;
};

// A framebuffer over textures it does not own.
class Framebuffer {
public:
  Framebuffer() = default;
  ~Framebuffer();
  Framebuffer(Framebuffer&& o) noexcept { *this = std::move(o); }
  Framebuffer& operator=(Framebuffer&& o) noexcept;
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  // Attaches colour textures to COLOR0.. and an optional depth texture; throws
  // std::runtime_error when the framebuffer is incomplete.
  void attach(const std::vector<const Texture2D*>& colors, const Texture2D* depth, bool depthHasStencil = false);
  void bind(int w, int h) const;
  GLuint id() const { return id_; }

private:
  GLuint id_ = 0;
};

// Draws one triangle covering the viewport (vertices from gl_VertexID; see
// shaders/post_fullscreen.vert). Uses a VAO owned by the current context's
// first caller: one GL context per process.
void drawFullscreenTriangle();

}  // namespace eyetooth
