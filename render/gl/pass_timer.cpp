#include "render/gl/pass_timer.h"

namespace eyetooth {

PassTimer::~PassTimer() {
  end();
  for (const Query& q : queries_)
    if (q.id) free_.push_back(q.id);
  if (!free_.empty()) glDeleteQueries(GLsizei(free_.size()), free_.data());
}

double PassTimer::nowMs() const {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - clock0_).count();
}

void PassTimer::begin(const std::string& pass) {
  end();
  if (mode_ == Mode::FinishAndClock) {
    glFinish();
    queries_.push_back({pass, 0, 0.0});
    startMs_ = nowMs();
    running_ = true;
    return;
  }
  GLuint id = 0;
  if (free_.empty()) {
    glCreateQueries(GL_TIME_ELAPSED, 1, &id);
  } else {
    id = free_.back();
    free_.pop_back();
  }
  glBeginQuery(GL_TIME_ELAPSED, id);
  queries_.push_back({pass, id, 0.0});
  running_ = true;
}

void PassTimer::end() {
  if (!running_) return;
  running_ = false;
  if (mode_ == Mode::FinishAndClock) {
    glFinish();
    queries_.back().ms = nowMs() - startMs_;
    return;
  }
  glEndQuery(GL_TIME_ELAPSED);
}

std::vector<std::pair<std::string, double>> PassTimer::results() {
  end();
  std::vector<std::pair<std::string, double>> out;
  for (const Query& q : queries_) {
    double ms = q.ms;
    if (q.id) {
      GLuint64 ns = 0;
      glGetQueryObjectui64v(q.id, GL_QUERY_RESULT, &ns);  // blocks until the GPU is done
      ms = double(ns) * 1e-6;
      free_.push_back(q.id);
    }
    auto it = out.begin();
    while (it != out.end() && it->first != q.pass) ++it;
    if (it == out.end()) out.emplace_back(q.pass, ms);
    else it->second += ms;
  }
  queries_.clear();
  return out;
}

}  // namespace eyetooth
