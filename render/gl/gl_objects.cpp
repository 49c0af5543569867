#include "render/gl/gl_objects.h"

#include <stdexcept>
#include <string>

namespace eyetooth {

Texture2D::Texture2D(GLenum internalFormat, int w, int h, int levels) : w_(w), h_(h), format_(internalFormat) {
  glCreateTextures(GL_TEXTURE_2D, 1, &id_);
  glTextureStorage2D(id_, levels, internalFormat, w, h);
  glTextureParameteri(id_, GL_TEXTURE_MIN_FILTER, levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
  glTextureParameteri(id_, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(id_, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(id_, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

Texture2D::~Texture2D() {
  if (id_) glDeleteTextures(1, &id_);
}

Texture2D& Texture2D::operator=(Texture2D&& o) noexcept {
  if (this != &o) {
    if (id_) glDeleteTextures(1, &id_);
    id_ = o.id_; w_ = o.w_; h_ = o.h_; format_ = o.format_;
    o.id_ = 0;
  }
  return *this;
}

Framebuffer::~Framebuffer() {
  if (id_) glDeleteFramebuffers(1, &id_);
}

Framebuffer& Framebuffer::operator=(Framebuffer&& o) noexcept {
  if (this != &o) {
    if (id_) glDeleteFramebuffers(1, &id_);
    id_ = o.id_;
    o.id_ = 0;
  }
  return *this;
}

void Framebuffer::attach(const std::vector<const Texture2D*>& colors, const Texture2D* depth, bool depthHasStencil) {
  if (!id_) glCreateFramebuffers(1, &id_);
  std::vector<GLenum> bufs;
  for (size_t i = 0; i < colors.size(); ++i) {
    glNamedFramebufferTexture(id_, GLenum(GL_COLOR_ATTACHMENT0 + i), colors[i]->id(), 0);
    bufs.push_back(GLenum(GL_COLOR_ATTACHMENT0 + i));
  }
  glNamedFramebufferDrawBuffers(id_, GLsizei(bufs.size()), bufs.data());
  if (depth)
    glNamedFramebufferTexture(id_, depthHasStencil ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT, depth->id(), 0);
  const GLenum status = glCheckNamedFramebufferStatus(id_, GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("framebuffer incomplete (status 0x" + std::to_string(status) + ")");
}

void Framebuffer::bind(int w, int h) const {
  glBindFramebuffer(GL_FRAMEBUFFER, id_);
  glViewport(0, 0, w, h);
}

void drawFullscreenTriangle() {
  static GLuint vao = 0;
  if (!vao) glCreateVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

}  // namespace eyetooth
