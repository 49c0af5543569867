#include "render/core/interaction.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "render/core/params.h"

namespace eyetooth {

Look interactionLook(const Look& look) {
  Look l = look;
  l.setI(P::shading_texture_anisotropy, 1);
  l.setI(P::shadow_quality, 1);  // fast
  // Skin's shadows per pixel instead of from the half-size mask: at an interaction frame's size
  // (~192×108) the mask's pass, bound by drawing the skin's triangles again, cost more than it
  // saved (the frame at divisor 6: 25-27 -> 21 ms on llvmpipe, the skin's draw +1 ms).
  l.setI(P::shadow_skin_resolution, 0);  // full
  return l;
}

InteractionFrame InteractionScale::frame(int width, int height) const {
  InteractionFrame f;
  f.divisor = divisor_;
  f.width = std::max(1, width / divisor_);
  f.height = std::max(1, height / divisor_);
  return f;
}

void InteractionScale::record(double renderMs, double otherMs) {
  if (!(renderMs >= 0.0)) return;  // NaN or negative: not a measurement
  const double other = otherMs >= 0.0 && std::isfinite(otherMs) ? otherMs : 0.0;
  if (renderMs + other > kInteractionBudgetMs) {
    divisor_ = std::min(divisor_ + 1, kInteractionMaxDivisor);
    return;
  }
  if (divisor_ > kInteractionMinDivisor) {
    // The render scales with the pixels, the rest of the UI frame does not.
    const double d = divisor_, finer = renderMs * (d * d) / ((d - 1.0) * (d - 1.0)) + other;
    if (finer <= 0.7 * kInteractionBudgetMs) --divisor_;
  }
}

void InteractionScale::settle(double frameMs, int atDivisor) {
  if (!(frameMs >= 0.0) || atDivisor < 1) return;
  // t(d) = frameMs (atDivisor / d)^2 <= budget  <=>  d >= atDivisor sqrt(frameMs / budget).
  const double d = double(atDivisor) * std::sqrt(frameMs / kInteractionBudgetMs);
  // 1e-9: a prediction on the budget up to sqrt's rounding keeps its divisor.
  divisor_ = std::clamp(int(std::ceil(d - 1e-9)), kInteractionMinDivisor, kInteractionMaxDivisor);
}

std::vector<int> equalCostBands(const std::vector<int>& rows, const std::vector<double>& ms, int height, int bands) {
  height = std::max(height, 1);
  bands = std::clamp(bands, 1, height);
  std::vector<int> out(size_t(bands) + 1);
  for (int i = 0; i <= bands; ++i) out[size_t(i)] = int(int64_t(height) * i / bands);
  // The measurement: boundaries from 0 to height, increasing, one time per band, finite and >= 0.
  const size_t m = ms.size();
  if (m == 0 || rows.size() != m + 1 || rows.front() != 0 || rows.back() != height) return out;
  double total = 0.0;
  for (size_t b = 0; b < m; ++b) {
    if (rows[b + 1] <= rows[b] || !std::isfinite(ms[b]) || ms[b] < 0.0) return out;
    total += ms[b];
  }
  if (!(total > 0.0)) return out;
  // Cost per row, with a floor of 1 % of the mean so that an empty band still gets rows.
  const double floor = 0.01 * total / height;
  std::vector<double> density(m);
  double sum = 0.0;
  for (size_t b = 0; b < m; ++b) {
    density[b] = ms[b] / (rows[b + 1] - rows[b]) + floor;
    sum += density[b] * (rows[b + 1] - rows[b]);
  }
  // Walk the cumulative cost; boundary i sits where it reaches sum * i / bands.
  size_t b = 0;
  double before = 0.0;  // cost below rows[b]
  for (int i = 1; i < bands; ++i) {
    const double target = sum * i / bands;
    while (b + 1 < m && before + density[b] * (rows[b + 1] - rows[b]) < target) {
      before += density[b] * (rows[b + 1] - rows[b]);
      ++b;
    }
    const int y = int(std::lround(rows[b] + (target - before) / density[b]));
    // At least one row per band, below and above.
    out[size_t(i)] = std::clamp(y, out[size_t(i) - 1] + 1, height - (bands - i));
  }
  // No band over twice the equal rows: a wrong guess of where the cost lies (the band prior's,
  // or a measurement the frame no longer matches) must not make one band the whole dear part
  // of the frame.
  const int cap = int((int64_t(2) * height + bands - 1) / bands);
  for (int i = 1; i < bands; ++i) out[size_t(i)] = std::min(out[size_t(i)], out[size_t(i) - 1] + cap);
  for (int i = bands - 1; i >= 1; --i) out[size_t(i)] = std::max(out[size_t(i)], out[size_t(i) + 1] - cap);
  return out;
}

}  // namespace eyetooth
