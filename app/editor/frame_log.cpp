#include "app/editor/frame_log.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

namespace eyetooth::editor {

void FrameLog::mark(const std::string& name) {
  const auto it = std::find(marks_.begin(), marks_.end(), name);
  current_ = size_t(it - marks_.begin());
  if (it == marks_.end()) marks_.push_back(name);
}

void FrameLog::record(double ms, bool moving) { frames_.push_back({ms, current_, moving}); }

double FrameLog::maxMs() const {
  double m = 0.0;
  for (const Frame& f : frames_) m = std::max(m, f.ms);
  return m;
}

namespace {
double round1(double v) { return std::round(v * 10.0) / 10.0; }
}  // namespace

std::string FrameLog::toJson() const {
  nlohmann::ordered_json j;
  j["frames"] = frames_.size();
  j["freeze_ms"] = kFreezeMs;
  j["max_ms"] = round1(maxMs());
  j["marks"] = nlohmann::ordered_json::array();
  // Sorted durations' mean and p95: the nearest-rank percentile (the value 95 % of the frames do
  // not exceed).
  auto mean = [](const std::vector<double>& ms) {
    double sum = 0.0;
    for (double v : ms) sum += v;
    return round1(sum / double(ms.size()));
  };
  auto p95 = [](const std::vector<double>& ms) {
    const size_t rank = size_t(std::ceil(0.95 * double(ms.size())));
    return round1(ms[std::max<size_t>(rank, 1) - 1]);
  };
  for (size_t m = 0; m < marks_.size(); ++m) {
    std::vector<double> ms, moving;
    for (const Frame& f : frames_)
      if (f.mark == m) {
        ms.push_back(f.ms);
        if (f.moving) moving.push_back(f.ms);
      }
    if (ms.empty()) continue;
    std::sort(ms.begin(), ms.end());
    std::sort(moving.begin(), moving.end());
    nlohmann::ordered_json e;
    e["mark"] = marks_[m];
    e["frames"] = ms.size();
    e["mean_ms"] = mean(ms);
    e["p95_ms"] = p95(ms);
    e["max_ms"] = round1(ms.back());
    e["over_freeze"] = size_t(ms.end() - std::upper_bound(ms.begin(), ms.end(), kFreezeMs));
    if (!moving.empty()) {
      e["moving_frames"] = moving.size();
      e["moving_mean_ms"] = mean(moving);
      e["moving_p95_ms"] = p95(moving);
    }
    j["marks"].push_back(e);
  }
  std::vector<size_t> order(frames_.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  const size_t n = std::min(kLongest, order.size());
  std::partial_sort(order.begin(), order.begin() + long(n), order.end(),
                    [&](size_t a, size_t b) { return frames_[a].ms > frames_[b].ms; });
  j["longest"] = nlohmann::ordered_json::array();
  for (size_t i = 0; i < n; ++i)
    j["longest"].push_back({{"mark", marks_[frames_[order[i]].mark]}, {"frame", order[i]}, {"ms", round1(frames_[order[i]].ms)}});
  return j.dump(2) + "\n";
}

}  // namespace eyetooth::editor
