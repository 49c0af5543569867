// A perspective camera built from the look's camera.* parameters.
#pragma once
#include <glm/glm.hpp>

namespace eyetooth {

class Look;

struct Camera {
  glm::vec3 position{0, 0, 4};
  glm::vec3 target{0, 0, 0};
  glm::vec3 up{0, 1, 0};
  float fovYDeg = 30.0f;      // vertical field of view
  float nearPlane = 0.01f, farPlane = 1000.0f;
  // A sub-pixel offset of the image, in NDC (2 px / size per pixel): projection() moves every
  // point by it. The editor's viewport at rest accumulates frames jittered by it (antialiasing).
  glm::vec2 jitterNdc{0.0f};

  static Camera fromLook(const Look& look);
  glm::mat4 view() const;
  glm::mat4 projection(float aspect) const;
  // World-space ray through pixel centre (px, py) of a w×h image, y down.
  void primaryRay(double px, double py, int w, int h, glm::dvec3& origin, glm::dvec3& dir) const;
};

// Focal length in mm on a 24 mm-high sensor for a vertical FOV, and back.
float focalLengthFromFov(float fovYDeg);
float fovFromFocalLength(float focalMm);

}  // namespace eyetooth
