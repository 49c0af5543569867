#include "render/core/pupil.h"

#include <algorithm>
#include <cmath>

#include "render/core/params.h"

namespace eyetooth {

double pupilDiameterMm(double L, double a, double age, bool bothEyes) {
  const double F = std::max(L, 1e-9) * a * (bothEyes ? 1.0 : 0.1);
  const double q = std::pow(F / 846.0, 0.41);
  const double dsd = 7.75 - 5.75 * (q / (q + 2.0));
  return dsd + (age - 28.58) * (0.021323 - 0.0095623 * dsd);
}

void PupilState::advance(double target, double dt, double tauConstrict, double tauDilate) {
  const double tau = std::max(target < diameter_ ? tauConstrict : tauDilate, 1e-6);
  diameter_ += (target - diameter_) * (1.0 - std::exp(-std::max(dt, 0.0) / tau));
}

double pupilTargetMm(const Look& look, double adaptingRadiance) {
  if (look.i(P::pupil_mode) == 1) return look.f(P::pupil_diameter);
  const double L = look.f(P::pupil_luminance_scale) * std::max(adaptingRadiance, 0.0);
  const double d = pupilDiameterMm(L, look.f(P::pupil_field_area), look.f(P::pupil_age));
  const ParamDesc& desc = paramDesc(P::pupil_diameter);
  return std::clamp(d, double(desc.min), double(desc.max));
}

}  // namespace eyetooth
