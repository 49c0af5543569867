// Optical properties of the face's tissues for the offline renderers (Virtual Light Stage,
// path-traced reference), per colour channel at the wavelengths of render/core/skin_color.h
// (610, 550, 460 nm), in mm^-1, and the diffusion profile the baker gathers with.
// Sources are cited per entry in media.cpp and tabled in docs/VIRTUAL_LIGHT_STAGE.md.
#pragma once
#include <glm/glm.hpp>
#include <string>

#include "render/core/shading_models.h"

namespace eyetooth {

class Look;

struct Medium {
  const char* name = "none";     // "skin", "dentin", ...
  bool scatters = false;         // false: an opaque Lambertian surface (no subsurface transport)
  glm::dvec3 absorption{0.0};    // sigma_a, mm^-1
  glm::dvec3 reducedScattering{0.0};  // sigma_s' = sigma_s (1 - g), mm^-1
  double ior = 1.4;              // relative to air
  const char* source = "";       // citation
};

// The medium of a shading model's tissue under `look` (skin from its melanin and haemoglobin).
Medium mediumFor(ShadingModel model, const Look& look);

// Diffuse mean free path l_d = 1 / sigma_tr, sigma_tr = sqrt(3 sigma_a (sigma_a + sigma_s')), mm.
glm::dvec3 diffuseMeanFreePath(const Medium& m);
// Total diffuse reflectance of a semi-infinite slab under the dipole (Jensen et al. 2001, eq. 5
// with the Groenhuis F_dr), per channel: the albedo the medium's multiple scattering gives.
glm::dvec3 diffusionAlbedo(const Medium& m);

// Christensen & Burley 2015's normalized diffusion profile for one channel,
//   R(r) = (exp(-r/d) + exp(-r/(3d))) / (8 pi d r),   integral over the plane = 1,
// with d = l_d / s and s = 1.9 - A + 3.5 (A - 0.8)^2 (their fit for the diffuse mean free path).
struct DiffusionProfile {
  double d = 0.0;  // shape parameter, mm (0: no scattering, a delta)
  static DiffusionProfile fromMedium(double meanFreePathMm, double albedo, double scale = 1.0);
  double eval(double r) const;          // R(r), mm^-2
  double cdf(double r) const;           // the fraction of the profile within radius r
  double radiusFor(double fraction) const;  // r with cdf(r) = fraction
  // Fraction of the profile that falls inside a disk of radius a around the centre: the weight of
  // a sample's own texel (the profile's 1/r singularity integrated exactly).
  double selfWeight(double a) const { return cdf(a); }
};

}  // namespace eyetooth
