#include "tests/test_looks.h"

#include "render/core/camera.h"

namespace eyetooth::test {

Look sphereLook() {
  Look look;
  look.setI(P::scene_model, 0);
  look.setV3(P::camera_position, {0, 0, 4});
  look.setV3(P::camera_target, {0, 0, 0});
  look.setF(P::camera_fov, 30.0f);
  return look;
}

std::vector<unsigned char> sphereInteriorMask(const Look& look, int w, int h) {
  const Camera cam = Camera::fromLook(look);
  std::vector<unsigned char> m(size_t(w) * h, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      glm::dvec3 o, d;
      cam.primaryRay(x + 0.5, y + 0.5, w, h, o, d);
      const double b = glm::dot(o, d), c = glm::dot(o, o) - 1.0, disc = b * b - c;
      if (disc < 0) continue;
      const glm::dvec3 n = glm::normalize(o + (-b - std::sqrt(disc)) * d);
      m[size_t(y) * w + x] = glm::dot(n, -d) > 0.25;
    }
  return m;
}

std::map<int, int> materialCounts(const Image& img) {
  std::map<int, int> n;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) ++n[int(img.at(x, y)[0] + 0.5f)];
  return n;
}

}  // namespace eyetooth::test
