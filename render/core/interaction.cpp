#include "render/core/interaction.h"

#include <algorithm>
#include <cmath>

#include "render/core/params.h"

namespace eyetooth {

Look interactionLook(const Look& look) {
  Look l = look;
  l.setI(P::shading_texture_anisotropy, 1);
  l.setI(P::shadow_quality, 1);  // fast
  return l;
}

InteractionFrame InteractionScale::frame(int width, int height) const {
  InteractionFrame f;
  f.divisor = divisor_;
  f.width = std::max(1, width / divisor_);
  f.height = std::max(1, height / divisor_);
  return f;
}

void InteractionScale::record(double frameMs) {
  if (!(frameMs >= 0.0)) return;  // NaN or negative: not a measurement
  if (frameMs > kInteractionBudgetMs) {
    divisor_ = std::min(divisor_ + 1, kInteractionMaxDivisor);
    return;
  }
  if (divisor_ > kInteractionMinDivisor) {
    const double d = divisor_, finer = frameMs * (d * d) / ((d - 1.0) * (d - 1.0));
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

}  // namespace eyetooth
