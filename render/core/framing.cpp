#include "render/core/framing.h"

#include <glm/gtc/matrix_transform.hpp>
#include <algorithm>
#include <cmath>

#include "render/core/params.h"

namespace eyetooth {

const std::vector<std::string>& viewNames() {
  static const std::vector<std::string> v = {"face",  "eyes",          "eye_right", "eye_left",
                                             "mouth", "three_quarter", "profile"};
  return v;
}

namespace {

struct Landmarks {
  bool haveEyes = false, haveMouth = false;
  glm::vec3 eyeRight{0.0f}, eyeLeft{0.0f}, mouth{0.0f};
  glm::vec3 lo{0.0f}, hi{0.0f};  // skin bounds, or all parts
};

Landmarks landmarks(const SceneParts& s) {
  Landmarks l;
  partBounds(s, ShadingModel::Skin, l.lo, l.hi);
  int nr = 0, nl = 0;
  for (const SceneEye& e : s.eyes) {
    if (e.subjectRight) l.eyeRight += e.apex, ++nr;
    else l.eyeLeft += e.apex, ++nl;
  }
  if (nr && nl) {
    l.eyeRight /= float(nr);
    l.eyeLeft /= float(nl);
    l.haveEyes = true;
  }
  // The mouth: the front of the teeth (the incisors), not the centre of the roots and molars.
  glm::vec3 tlo, thi;
  bool teeth = false;
  for (const ScenePart& p : s.parts) teeth = teeth || (p.model == ShadingModel::Teeth && p.visible);
  if (teeth && partBounds(s, ShadingModel::Teeth, tlo, thi)) {
    const float front = thi.z - 0.15f * (thi.z - tlo.z);
    glm::dvec3 sum(0.0);
    size_t n = 0;
    for (const ScenePart& p : s.parts) {
      if (p.model != ShadingModel::Teeth || !p.visible || !p.mesh) continue;
      for (const glm::vec3& v : p.mesh->positions) {
        const glm::vec3 w = glm::vec3(p.transform * glm::vec4(v, 1.0f));
        if (w.z >= front) sum += glm::dvec3(w), ++n;
      }
    }
    l.mouth = n ? glm::vec3(sum / double(n)) : 0.5f * (tlo + thi);
    l.mouth.z = thi.z;
    l.haveMouth = true;
  }
  return l;
}

}  // namespace

std::string applyView(const SceneParts& s, const std::string& view, float aspect, Look& look) {
  bool known = false;
  for (const auto& v : viewNames()) known = known || v == view;
  if (!known) {
    std::string msg = "unknown view '" + view + "' (face, eyes, eye_right, eye_left, mouth, three_quarter, profile)";
    if (auto sug = suggestName(view, viewNames()); !sug.empty()) msg = "unknown view '" + view + "' (did you mean '" + sug + "'?)";
    return msg;
  }
  const Landmarks l = landmarks(s);
  const float tanHalf = std::tan(glm::radians(look.f(P::camera_fov)) * 0.5f);
  aspect = std::max(aspect, 0.1f);
  glm::vec3 target = 0.5f * (l.lo + l.hi);
  float halfH = 0.5f * (l.hi.y - l.lo.y), halfW = 0.5f * (l.hi.x - l.lo.x);
  glm::vec3 front = s.faceFront;
  float yaw = 0.0f;  // about +y, the subject turning to their right (camera towards image left)
  float frontZ = l.hi.z;  // the nearest surface along the view, for the camera's distance
  if (l.haveEyes) {
    const glm::vec3 eyesMid = 0.5f * (l.eyeRight + l.eyeLeft);
    const float ipd = glm::length(l.eyeLeft - l.eyeRight);
    const glm::vec3 mouth = l.haveMouth ? l.mouth : eyesMid - glm::vec3(0, 1.1f * ipd, 0);
    const float eyesToMouth = std::max(eyesMid.y - mouth.y, 0.5f * ipd);
    if (view == "face" || view == "three_quarter" || view == "profile") {
      // Brow to chin: about 1.1 eyes-to-mouth above the eyes' line and 1.4 below the mouth... framed with margin.
      target = glm::vec3(eyesMid.x, 0.5f * (eyesMid.y + mouth.y) + 0.05f * eyesToMouth, eyesMid.z);
      halfH = 1.45f * eyesToMouth;
      halfW = 1.25f * ipd;
      if (view == "three_quarter") yaw = 35.0f;
      if (view == "profile") yaw = 90.0f;
    } else if (view == "eyes") {
      target = eyesMid;
      halfW = 0.95f * ipd;
      halfH = 0.3f * ipd;
    } else if (view == "eye_right" || view == "eye_left") {
      target = view == "eye_right" ? l.eyeRight : l.eyeLeft;
      halfW = halfH = 0.28f * ipd;
    } else if (view == "mouth") {
      target = mouth;
      halfW = 0.75f * ipd;
      halfH = 0.4f * ipd;
    }
    frontZ = target.z;
  } else if (view != "face") {
    if (view == "three_quarter") yaw = 35.0f;
    if (view == "profile") yaw = 90.0f;
  }
  halfH = std::max({halfH, halfW / aspect, 1e-3f});
  const float dist = halfH / tanHalf + std::max(0.0f, frontZ - target.z);
  const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), glm::radians(-yaw), glm::vec3(0, 1, 0));
  const glm::vec3 dir = glm::normalize(glm::vec3(turn * glm::vec4(front, 0.0f)));
  look.setV3(P::camera_target, target);
  look.setV3(P::camera_position, target + dir * dist);
  return "";
}

}  // namespace eyetooth
