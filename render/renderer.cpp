#include "render/renderer.h"

#include <cmath>
#include <stdexcept>

#include "render/camera.h"
#include "render/params.h"
#include "render/pass_background.h"
#include "render/pass_ao.h"
#include "render/pass_composite.h"
#include "render/pass_surface.h"
#include "render/pass_tonemap.h"
#include "render/shader_program.h"

namespace eyetooth {

Renderer::Renderer(ShaderLibrary& shaders) : shaders_(shaders) {}
Renderer::~Renderer() = default;

void Renderer::render(const Look& look, int width, int height) {
  if (width < 1 || height < 1 || width > kMaxImageDim || height > kMaxImageDim)
    throw std::runtime_error("image size " + std::to_string(width) + "x" + std::to_string(height) +
                             " is outside 1.." + std::to_string(kMaxImageDim));
  targets_.ensure(width, height);
  const Camera camera = Camera::fromLook(look);
  Scene scene = assets_.build(look);
  scene.pupilDiameterMm = float(pupil_.diameter());
  env_.update(shaders_, look);
  scene.environment = &env_;
  runSurfacePass(shaders_, scene, camera, look, targets_);
  runBackgroundPass(shaders_, camera, look, &env_, targets_);
  runAoPass(shaders_, look, camera.projection(float(width) / float(height)), camera.view(), targets_);
  runCompositePass(shaders_, look, targets_);
  runTonemapPass(shaders_, look, targets_);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

double Renderer::adaptingRadiance(const Look& look) {
  const Scene scene = assets_.build(look);
  if (scene.pupilProbes.empty()) return 0.0;
  double sum = 0.0;
  for (const glm::vec3& probe : scene.pupilProbes) {
    for (const LightParams& L : kLightParams) {
      if (!look.b(L.enabled)) continue;
      const glm::vec3 rgb = look.v3(L.color) * look.f(L.intensity);
      const double luminance = 0.2126 * rgb.r + 0.7152 * rgb.g + 0.0722 * rgb.b;  // Rec.709 Y
      glm::vec3 l = look.v3(L.position);
      double e = luminance;
      if (look.i(L.type) == 1) {
        const glm::vec3 d = l - probe;
        e /= std::max(double(glm::dot(d, d)), 1e-12);
        l = d;
      }
      sum += e * std::max(0.0f, glm::dot(glm::normalize(l), scene.faceFront));
    }
  }
  sum /= double(scene.pupilProbes.size()) * 3.14159265358979323846;
  // The environment: E_d is irradiance / π already, i.e. the radiance of an equivalent uniform field.
  env_.update(shaders_, look);  // loads/prefilters once; cheap when nothing changed
  const glm::vec3 ed = env_.diffuseAt(scene.faceFront, look);
  return sum + 0.2126 * ed.r + 0.7152 * ed.g + 0.0722 * ed.b;
}

void Renderer::updatePupil(const Look& look, double dt) {
  const double target = pupilTargetMm(look, adaptingRadiance(look));
  if (dt < 0.0 || look.i(P::pupil_mode) == 1) pupil_.settle(target);
  else pupil_.advance(target, dt, look.f(P::pupil_constriction_time), look.f(P::pupil_dilation_time));
}

namespace {

Image readTexture(const Texture2D& tex, GLenum type) {
  const int w = tex.width(), h = tex.height();
  Image img(w, h, 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  if (type == GL_FLOAT) {
    glGetTextureImage(tex.id(), 0, GL_RGBA, GL_FLOAT, GLsizei(img.pixels.size() * sizeof(float)),
                      img.pixels.data());
  } else {
    std::vector<unsigned char> bytes(size_t(w) * h * 4);
    glGetTextureImage(tex.id(), 0, GL_RGBA, GL_UNSIGNED_BYTE, GLsizei(bytes.size()), bytes.data());
    for (size_t i = 0; i < bytes.size(); ++i) img.pixels[i] = bytes[i] / 255.0f;
  }
  // GL rows start at the bottom; Image rows start at the top.
  const size_t row = size_t(w) * 4;
  for (int y = 0; y < h / 2; ++y)
    std::swap_ranges(img.pixels.begin() + y * row, img.pixels.begin() + (y + 1) * row,
                     img.pixels.begin() + (h - 1 - y) * row);
  return img;
}

}  // namespace

Image Renderer::readLinear(const Look& look) const {
  Image img = readTexture(targets_.composited, GL_FLOAT);
  const float scale = std::exp2(look.f(P::post_exposure));
  for (size_t i = 0; i < img.pixels.size(); ++i) {
    float& x = img.pixels[i];
    if (!std::isfinite(x)) x = 0.0f;
    if (i % 4 != 3) x *= scale;
  }
  return img;
}

const char* aovName(Aov a) {
  switch (a) {
    case Aov::Diffuse: return "diffuse";
    case Aov::Specular: return "specular";
    case Aov::Ao: return "ao";
    case Aov::Normal: return "normal";
    case Aov::Depth: return "depth";
    case Aov::MaterialId: return "material";
  }
  return "?";
}

std::vector<Aov> Renderer::availableAovs() const {
  return {Aov::Diffuse, Aov::Specular, Aov::Ao, Aov::Normal, Aov::Depth, Aov::MaterialId};
}

Image Renderer::readAov(Aov aov, const Look& look) const {
  const float exposure = std::exp2(look.f(P::post_exposure));
  auto scaled = [&](Image img, float s, bool sanitize) {
    for (size_t i = 0; i < img.pixels.size(); ++i) {
      float& x = img.pixels[i];
      if (sanitize && !std::isfinite(x)) x = 0.0f;
      if (i % 4 != 3) x *= s;
    }
    return img;
  };
  switch (aov) {
    case Aov::Diffuse: return scaled(readTexture(targets_.diffuse, GL_FLOAT), exposure, true);
    case Aov::Specular: return scaled(readTexture(targets_.specular, GL_FLOAT), exposure, true);
    case Aov::Normal:
    case Aov::MaterialId: {
      Image img = readTexture(targets_.normalMaterial, GL_FLOAT);
      for (size_t p = 0; p < img.pixels.size(); p += 4) {
        const bool covered = img.pixels[p + 3] > 0.5f;
        if (aov == Aov::MaterialId) {
          img.pixels[p] = img.pixels[p + 3];
          img.pixels[p + 1] = img.pixels[p + 2] = 0.0f;
        }
        img.pixels[p + 3] = covered ? 1.0f : 0.0f;
      }
      return img;
    }
    case Aov::Ao: {
      Image img = readTexture(targets_.ao, GL_FLOAT);  // R16F reads back as (ao, 0, 0, 1)
      return img;
    }
    case Aov::Depth: break;
  }
  const int w = targets_.width, h = targets_.height;
  Image img(w, h, 4);
  std::vector<float> z(size_t(w) * h);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTextureImage(targets_.depth.id(), 0, GL_DEPTH_COMPONENT, GL_FLOAT, GLsizei(z.size() * sizeof(float)), z.data());
  const Camera cam = Camera::fromLook(look);
  const double n = cam.nearPlane, f = cam.farPlane;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float d = z[size_t(h - 1 - y) * w + x];  // GL rows start at the bottom
      float* px = img.at(x, y);
      if (d >= 1.0f) continue;  // background: 0 with alpha 0
      const double ndc = 2.0 * d - 1.0;
      px[0] = float(2.0 * n * f / (f + n - ndc * (f - n)));  // eye-space depth for a GL perspective projection
      px[3] = 1.0f;
    }
  return img;
}

Image Renderer::readDisplay() const { return readTexture(targets_.display, GL_UNSIGNED_BYTE); }

}  // namespace eyetooth
