// GPU time per pass of a frame, from GL_TIME_ELAPSED queries (core since GL 3.3). The
// renderer brackets each pass with begin(name) when a timer is attached (the bench does;
// the editor and the CLI do not, so they pay nothing). Queries of one name add up (e.g.
// both AO draws are "ao" and "blur"); results() waits for the GPU.
// On llvmpipe the queries overlap (a pass's query starts when it is binned, while the
// previous pass still rasterizes), so Mode::FinishAndClock also exists: glFinish() at each
// boundary and the CPU clock, exact on a CPU device and pessimistic (no overlap) on a GPU.
#pragma once
#include <chrono>
#include <string>
#include <utility>
#include <vector>

#include "render/gl/gl.h"

namespace eyetooth {

class PassTimer {
public:
  enum class Mode { GpuQueries, FinishAndClock };
  explicit PassTimer(Mode mode = Mode::GpuQueries) : mode_(mode) {}
  ~PassTimer();
  PassTimer(const PassTimer&) = delete;
  PassTimer& operator=(const PassTimer&) = delete;

  // Ends the running pass (if any) and starts timing `pass`.
  void begin(const std::string& pass);
  // Ends the running pass.
  void end();
  // The finished passes' GPU times in ms, summed by name, in first-seen order; waits for
  // the queries and clears them for the next frame.
  std::vector<std::pair<std::string, double>> results();

private:
  struct Query { std::string pass; GLuint id; double ms; };
  Mode mode_;
  double startMs_ = 0;
  std::vector<Query> queries_;   // this frame's, in order
  std::vector<GLuint> free_;     // query objects to reuse
  bool running_ = false;
  std::chrono::steady_clock::time_point clock0_ = std::chrono::steady_clock::now();
  double nowMs() const;
};

}  // namespace eyetooth
