// Pupil that adapts to light (spec 1.5, "control of pupil radius").
// Steady state: Watson & Yellott 2012, "A unified formula for light-adapted
// pupil size" (J. Vision 12(10):12), built on Stanley & Davies 1995:
//   F = L · a · M            (L luminance cd/m², a field area deg², M = 1 both eyes, 0.1 one)
//   D_SD(F) = 7.75 − 5.75 · (F/846)^0.41 / ((F/846)^0.41 + 2)
//   D = D_SD + (y − 28.58) · (0.021323 − 0.0095623 · D_SD)     (y: age in years)
// D in mm: ≈ 2 mm in bright daylight (10⁴ cd/m²), ≈ 7.5 mm in the dark (10⁻³ cd/m²).
// Dynamics: first-order approach to the steady state with a fast constriction
// and a slower dilation time constant (Pamplona et al. 2009: constriction settles
// in about a second, dilation takes several).
#pragma once

namespace eyetooth {

class Look;

// Steady-state pupil diameter in mm for adapting luminance L (cd/m²).
double pupilDiameterMm(double luminance, double fieldAreaDeg2, double ageYears, bool bothEyes = true);

class PupilState {
public:
  double diameter() const { return diameter_; }
  // Jumps to the target (turntables settle the pupil before frame 0).
  void settle(double targetMm) { diameter_ = targetMm; }
  // Moves towards the target over dt seconds with time constant tauConstrict
  // when shrinking and tauDilate when growing.
  void advance(double targetMm, double dt, double tauConstrict, double tauDilate);

private:
  double diameter_ = 4.0;
};

// Target diameter for the look: manual diameter, or the formula at the
// adapting luminance pupil.luminance_scale · radiance (scene radiance units).
double pupilTargetMm(const Look& look, double adaptingRadiance);

}  // namespace eyetooth
