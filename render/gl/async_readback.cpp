#include "render/gl/async_readback.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace eyetooth {

AsyncReadback::AsyncReadback(int slots) : slots_(size_t(std::clamp(slots, 1, 8))) {}

AsyncReadback::~AsyncReadback() {
  for (Slot& s : slots_) {
    if (s.fence) glDeleteSync(s.fence);
    if (!s.buffers.empty()) glDeleteBuffers(GLsizei(s.buffers.size()), s.buffers.data());
  }
}

void AsyncReadback::submit(int64_t tag, const std::vector<ReadbackSource>& sources) {
  if (full()) throw std::logic_error("AsyncReadback::submit: every slot is in flight; collect() first");
  Slot& s = slots_[size_t((head_ + count_) % int(slots_.size()))];
  s.tag = tag;
  s.used.assign(sources.size(), 0);
  if (s.buffers.size() < sources.size()) {
    const size_t old = s.buffers.size();
    s.buffers.resize(sources.size(), 0);
    s.capacity.resize(sources.size(), 0);
    glCreateBuffers(GLsizei(sources.size() - old), s.buffers.data() + old);
  }
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  for (size_t i = 0; i < sources.size(); ++i) {
    const size_t bytes = sources[i].bytes();
    if (s.capacity[i] < bytes) {  // immutable storage: replace the buffer when it must grow
      glDeleteBuffers(1, &s.buffers[i]);
      glCreateBuffers(1, &s.buffers[i]);
      glNamedBufferStorage(s.buffers[i], GLsizeiptr(bytes), nullptr, GL_MAP_READ_BIT | GL_CLIENT_STORAGE_BIT);
      s.capacity[i] = bytes;
    }
    glBindBuffer(GL_PIXEL_PACK_BUFFER, s.buffers[i]);
    // With a pack buffer bound the pointer argument is an offset into it.
    glGetTextureImage(sources[i].texture, 0, sources[i].format, sources[i].type, GLsizei(bytes), nullptr);
    s.used[i] = bytes;
  }
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  s.fence = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
  glFlush();  // the fence must reach the GPU, or a later wait could never return
  ++count_;
}

ReadbackFrame AsyncReadback::collect(std::vector<std::vector<unsigned char>> reuse) {
  if (empty()) throw std::logic_error("AsyncReadback::collect: nothing in flight");
  Slot& s = slots_[size_t(head_)];
  head_ = (head_ + 1) % int(slots_.size());
  --count_;
  // 1 s per wait, a minute in all: a GPU that takes longer than that has hung.
  GLenum r = GL_TIMEOUT_EXPIRED;
  for (int i = 0; i < 60 && r == GL_TIMEOUT_EXPIRED; ++i)
    r = glClientWaitSync(s.fence, GL_SYNC_FLUSH_COMMANDS_BIT, GLuint64(1000000000));
  glDeleteSync(s.fence);
  s.fence = nullptr;
  if (r != GL_ALREADY_SIGNALED && r != GL_CONDITION_SATISFIED)
    throw std::runtime_error("GPU readback did not finish (glClientWaitSync " + std::to_string(r) + ")");
  ReadbackFrame out;
  out.tag = s.tag;
  out.data = std::move(reuse);
  out.data.resize(s.used.size());
  for (size_t i = 0; i < s.used.size(); ++i) {
    if (s.used[i] == 0) {
      out.data[i].clear();
      continue;
    }
    const void* p = glMapNamedBufferRange(s.buffers[i], 0, GLsizeiptr(s.used[i]), GL_MAP_READ_BIT);
    if (!p) throw std::runtime_error("cannot map the readback buffer");
    // assign, not resize + memcpy: one pass over the frame's bytes instead of a zero-fill first
    // (into the reused buffer's memory when it is large enough).
    const auto* bytes = static_cast<const unsigned char*>(p);
    out.data[i].assign(bytes, bytes + s.used[i]);
    glUnmapNamedBuffer(s.buffers[i]);
  }
  return out;
}

}  // namespace eyetooth
