#include "render/cpu_reference.h"

#include <cmath>

#include "render/camera.h"
#include "render/params.h"
#include "render/shading.h"

namespace eyetooth {

namespace {

struct LightDesc { P enabled, type, color, intensity, position; };
const LightDesc kLights[] = {
    {P::light0_enabled, P::light0_type, P::light0_color, P::light0_intensity, P::light0_position},
    {P::light1_enabled, P::light1_type, P::light1_color, P::light1_intensity, P::light1_position},
    {P::light2_enabled, P::light2_type, P::light2_color, P::light2_intensity, P::light2_position},
    {P::light3_enabled, P::light3_type, P::light3_color, P::light3_intensity, P::light3_position},
};

}  // namespace

glm::dvec3 shadeReferencePoint(const Look& look, const glm::dvec3& p, const glm::dvec3& ng, const glm::dvec3& v,
                               const ReferenceOptions& options) {
  const glm::dvec3 albedo(look.v3(P::surface_diffuse_albedo));
  const double specAlbedo = look.f(P::surface_specular_albedo);
  const double k = look.f(P::surface_specular_exponent);
  const double ior = look.f(P::surface_ior);
  const bool lambertModel = look.i(P::shading_diffuse_model) == 1;
  glm::dvec3 c(0.0);
  for (const LightDesc& L : kLights) {
    if (!look.b(L.enabled)) continue;
    const glm::dvec3 pos(look.v3(L.position));
    glm::dvec3 l, e = glm::dvec3(look.v3(L.color)) * double(look.f(L.intensity));
    if (look.i(L.type) == 1) {  // point
      const glm::dvec3 d = pos - p;
      const double d2 = std::max(glm::dot(d, d), 1e-12);
      l = d / std::sqrt(d2);
      e /= d2;
    } else {
      l = glm::normalize(pos);
    }
    const double nl = glm::dot(ng, l);
    glm::dvec3 contrib(0.0);
    if (options.diffuse) contrib += albedo * (lambertModel ? shading::lambert(nl) : shading::softTerminator(nl));
    if (options.specular) contrib += glm::dvec3(specAlbedo * shading::specular(ng, ng, l, v, k, ior));
    c += e * contrib;
  }
  return c;
}

Image renderReferenceSphere(const Look& look, int width, int height, const ReferenceOptions& options) {
  const Camera cam = Camera::fromLook(look);
  const double exposure = std::exp2(double(look.f(P::post_exposure)));
  const glm::dvec3 bg(look.v3(P::background_color));
  Image img(width, height, 4);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      glm::dvec3 o, d;
      cam.primaryRay(x + 0.5, y + 0.5, width, height, o, d);
      float* px = img.at(x, y);
      // |o + t d|² = 1
      const double b = glm::dot(o, d), c = glm::dot(o, o) - 1.0, disc = b * b - c;
      if (disc < 0.0) {
        px[0] = float(bg.r * exposure); px[1] = float(bg.g * exposure); px[2] = float(bg.b * exposure); px[3] = 0.0f;
        continue;
      }
      const double t = -b - std::sqrt(disc);
      const glm::dvec3 p = o + t * d, n = glm::normalize(p), v = -d;
      const glm::dvec3 rgb = shadeReferencePoint(look, p, n, v, options) * exposure;
      px[0] = float(rgb.r); px[1] = float(rgb.g); px[2] = float(rgb.b); px[3] = 1.0f;
    }
  return img;
}

}  // namespace eyetooth
