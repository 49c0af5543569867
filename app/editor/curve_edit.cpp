#include "app/editor/curve_edit.h"

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>

namespace eyetooth::editor {

namespace {
glm::vec2 clamp01(glm::vec2 p) {
  if (!std::isfinite(p.x)) p.x = 0.0f;
  if (!std::isfinite(p.y)) p.y = 0.0f;
  return glm::clamp(p, glm::vec2(0.0f), glm::vec2(1.0f));
}
}  // namespace

int curveInsert(Curve& c, glm::vec2 p) {
  if (int(c.size()) >= kCurveMaxPoints) return -1;
  p = clamp01(p);
  auto it = std::lower_bound(c.begin(), c.end(), p.x, [](const glm::vec2& q, float x) { return q.x < x; });
  if (it != c.end() && it->x - p.x < kCurveMinGap) return -1;
  if (it != c.begin() && p.x - std::prev(it)->x < kCurveMinGap) return -1;
  const int i = int(it - c.begin());
  c.insert(it, p);
  return i;
}

int curveMove(Curve& c, int i, glm::vec2 p) {
  if (i < 0 || i >= int(c.size())) return -1;
  p = clamp01(p);
  const float lo = i > 0 ? c[i - 1].x + kCurveMinGap : 0.0f;
  const float hi = i + 1 < int(c.size()) ? c[i + 1].x - kCurveMinGap : 1.0f;
  if (lo <= hi) p.x = std::clamp(p.x, lo, hi);
  else p.x = c[i].x;  // squeezed between neighbours: keep x
  c[i] = p;
  return i;
}

bool curveDelete(Curve& c, int i) {
  if (i < 0 || i >= int(c.size()) || int(c.size()) <= kCurveMinPoints) return false;
  c.erase(c.begin() + i);
  return true;
}

int curveHit(const Curve& c, glm::vec2 p, glm::vec2 scale, float radius) {
  int best = -1;
  float bestD = radius * radius;
  for (int i = 0; i < int(c.size()); ++i) {
    const glm::vec2 d = (c[i] - p) * scale;
    const float d2 = glm::dot(d, d);
    if (d2 <= bestD) {
      bestD = d2;
      best = i;
    }
  }
  return best;
}

void curveSanitize(Curve& c) {
  for (auto& p : c) p = clamp01(p);
  std::stable_sort(c.begin(), c.end(), [](const glm::vec2& a, const glm::vec2& b) { return a.x < b.x; });
  Curve out;
  for (const auto& p : c)
    if (out.empty() || p.x - out.back().x >= kCurveMinGap) out.push_back(p);
  if (int(out.size()) > kCurveMaxPoints) out.resize(kCurveMaxPoints);
  if (out.empty()) out = {{0.0f, 0.0f}, {1.0f, 1.0f}};
  if (out.size() == 1) {
    const float y = out[0].y;
    out = {{0.0f, y}, {1.0f, y}};
  }
  c = out;
}

}  // namespace eyetooth::editor
