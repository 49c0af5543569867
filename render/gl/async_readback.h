// Asynchronous texture readback through a ring of pixel-pack buffers (PBOs).
//
//   submit(tag, sources)  glGetTextureImage into this slot's PBOs + a fence; on a GPU it
//                         returns at once and the copy runs after the frame's draws.
//   collect()             waits for the oldest slot's fence, maps its PBOs, copies the
//                         bytes out and frees the slot.
//
// With a ring of N slots the CPU touches frame i's pixels while frames i+1..i+N-1 render,
// so readback never stalls the pipeline (Mesa llvmpipe renders on the CPU: there the copy
// happens inside submit(), and the gain comes from encoding on other threads).
// Needs a current GL 4.5 context on the calling thread; not thread-safe.
#pragma once
#include <cstdint>
#include <vector>

#include "render/gl/gl.h"

namespace eyetooth {

// One texture's level 0, read as `format`/`type` (e.g. GL_RGBA/GL_FLOAT, GL_DEPTH_COMPONENT/GL_FLOAT).
struct ReadbackSource {
  GLuint texture = 0;
  GLenum format = GL_RGBA;
  GLenum type = GL_FLOAT;
  int width = 0, height = 0;
  int bytesPerPixel = 16;  // of format × type with GL_PACK_ALIGNMENT 1
  size_t bytes() const { return size_t(width) * height * bytesPerPixel; }
};

// A collected frame: one byte buffer per source, rows bottom-up as GL stores them.
struct ReadbackFrame {
  int64_t tag = 0;
  std::vector<std::vector<unsigned char>> data;
};

class AsyncReadback {
public:
  explicit AsyncReadback(int slots = 2);  // frames in flight, 1..8
  ~AsyncReadback();
  AsyncReadback(const AsyncReadback&) = delete;
  AsyncReadback& operator=(const AsyncReadback&) = delete;

  int slots() const { return int(slots_.size()); }
  int inFlight() const { return count_; }
  bool full() const { return count_ == int(slots_.size()); }
  bool empty() const { return count_ == 0; }

  // Starts the copies of one frame. Throws std::logic_error when full().
  void submit(int64_t tag, const std::vector<ReadbackSource>& sources);
  // Waits for and returns the oldest submitted frame. Throws std::logic_error when empty(),
  // std::runtime_error when the wait or the mapping fails. `reuse`: the buffers of a frame
  // already encoded, filled again instead of fresh ones (a turntable's frame at 1280x720 is
  // ~40 MB; new memory costs its page faults every frame).
  ReadbackFrame collect(std::vector<std::vector<unsigned char>> reuse = {});

private:
  struct Slot {
    std::vector<GLuint> buffers;
    std::vector<size_t> capacity, used;
    GLsync fence = nullptr;
    int64_t tag = 0;
  };
  std::vector<Slot> slots_;
  int head_ = 0, count_ = 0;  // oldest in-flight slot, number in flight
};

}  // namespace eyetooth
