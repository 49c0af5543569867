#include "render/gl/scene.h"

#include <glm/gtc/matrix_transform.hpp>
#include <algorithm>
#include <cstring>

#include "render/core/eye_model.h"
#include "render/core/eye_textures.h"
#include "render/core/params.h"
#include "render/core/teeth_model.h"
#include "shaders/common_constants.h"

namespace eyetooth {

namespace {

// An RGBA16F texture with mipmaps from a CPU image (row 0 at the top -> GL's bottom row).
Texture2D uploadTexture(const Image& img, GLenum wrapS) {
  int levels = 1;
  for (int d = std::max(img.width, img.height); d > 1; d /= 2) ++levels;
  Texture2D tex(GL_RGBA16F, img.width, img.height, levels);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const size_t row = size_t(img.width) * 4;
  std::vector<float> flipped(img.pixels.size());
  for (int y = 0; y < img.height; ++y)
    std::copy_n(img.pixels.begin() + (img.height - 1 - y) * row, row, flipped.begin() + y * row);
  glTextureSubImage2D(tex.id(), 0, 0, 0, img.width, img.height, GL_RGBA, GL_FLOAT, flipped.data());
  glGenerateTextureMipmap(tex.id());
  glTextureParameteri(tex.id(), GL_TEXTURE_WRAP_S, wrapS);
  glTextureParameterf(tex.id(), GL_TEXTURE_MAX_ANISOTROPY, 8.0f);
  return tex;
}

}  // namespace

struct SceneAssets::EyeAssets {
  EyeGeometry geometry;
  bool hasMesh = false;
  GpuMesh mesh;
  std::string irisKey, scleraKey;
  Texture2D iris, sclera;
};

struct SceneAssets::TeethAssets {
  std::string key;
  GpuMesh teeth, gums;
  Cylinder cylinders[2];
};

SceneAssets::SceneAssets() = default;
SceneAssets::~SceneAssets() = default;

Scene SceneAssets::build(const Look& look) {
  Scene scene;
  const glm::mat4 head =
      glm::rotate(glm::mat4(1.0f), glm::radians(look.f(P::scene_rotation_y)), glm::vec3(0, 1, 0));
  scene.faceFront = glm::vec3(head * glm::vec4(0, 0, 1, 0));

  if (look.i(P::scene_model) == 0) {  // the reference sphere
    if (!sphere_) sphere_ = std::make_unique<GpuMesh>(makeUvSphere(1.0f, 256, 128));
    scene.objects.push_back({sphere_.get(), head, ET_MATERIAL_SURFACE, "surface.frag", {}});
    return scene;
  }

  const int model = look.i(P::scene_model);
  if (model == 1 || model == 3) addEyes(look, head, scene);
  if (model == 2 || model == 3) addTeeth(look, head, scene);
  return scene;
}

void SceneAssets::addTeeth(const Look& look, const glm::mat4& head, Scene& scene) {
  if (!teeth_) teeth_ = std::make_unique<TeethAssets>();
  TeethAssets& t = *teeth_;
  const DentitionParams p = dentitionFromLook(look);
  const std::string key = std::to_string(p.archWidth) + "|" + std::to_string(p.archDepth) + "|" +
                          std::to_string(p.archShape) + "|" + std::to_string(p.variation) + "|" +
                          std::to_string(p.wear) + "|" + std::to_string(p.seed);
  if (key != t.key) {
    const Dentition d = makeDentition(p);
    t.teeth = GpuMesh(d.teeth);
    t.gums = GpuMesh(d.gums);
    t.cylinders[0] = d.cylinders[0];
    t.cylinders[1] = d.cylinders[1];
    t.key = key;
  }
  const glm::mat4 m = glm::translate(head, look.v3(P::teeth_position));
  for (int a = 0; a < 2; ++a) {
    scene.cylinderPoint[a] = glm::vec3(t.cylinders[a].point);
    scene.cylinderAxis[a] = glm::vec3(t.cylinders[a].axis);
  }
  scene.objects.push_back({&t.teeth, m, ET_MATERIAL_TEETH, "teeth.frag", {}});
  scene.objects.push_back({&t.gums, m, ET_MATERIAL_GUMS, "teeth.frag", {}});
}

void SceneAssets::addEyes(const Look& look, const glm::mat4& head, Scene& scene) {
  // A pair of eyes in millimetres, centred on the origin, looking down +z.
  if (!eye_) eye_ = std::make_unique<EyeAssets>();
  EyeAssets& e = *eye_;
  const EyeGeometry g = EyeGeometry::fromLook(look);
  if (!e.hasMesh || std::memcmp(&g, &e.geometry, sizeof g) != 0) {
    e.geometry = g;
    e.mesh = GpuMesh(makeEyeballMesh(g));
    e.hasMesh = true;
  }
  const int size = look.i(P::eye_texture_size);
  IrisTextureParams ip{IrisColor(look.i(P::iris_color)), uint32_t(look.i(P::iris_seed)), size};
  if (ip.key() != e.irisKey) {
    e.iris = uploadTexture(cachedIrisTexture(ip), GL_REPEAT);
    e.irisKey = ip.key();
  }
  ScleraTextureParams sp{uint32_t(look.i(P::sclera_seed)), look.f(P::sclera_vascularity), size};
  if (sp.key() != e.scleraKey) {
    e.sclera = uploadTexture(cachedScleraTexture(sp), GL_CLAMP_TO_EDGE);
    e.scleraKey = sp.key();
  }
  scene.eyeGeometry = glm::vec4(float(g.apexZ()), float(g.limbusZ()), float(g.irisZ()), float(g.capHeight()));

  const float halfIpd = 0.5f * look.f(P::eye_interpupillary_distance);
  struct Side { float x, yaw, pitch; bool mirror; };
  // The subject's right eye is on image left (-x) for a camera in front of the face.
  const Side sides[2] = {{-halfIpd, look.f(P::eye_right_yaw), look.f(P::eye_right_pitch), false},
                         {+halfIpd, look.f(P::eye_left_yaw), look.f(P::eye_left_pitch), true}};
  for (const Side& s : sides) {
    glm::mat4 m = glm::translate(head, glm::vec3(s.x, 0, 0));
    m = glm::rotate(m, glm::radians(s.yaw), glm::vec3(0, 1, 0));
    m = glm::rotate(m, glm::radians(-s.pitch), glm::vec3(1, 0, 0));
    // Mirror the left eye so its texture's nasal side faces the nose (vessel layout is not symmetric).
    if (s.mirror) m = glm::scale(m, glm::vec3(-1, 1, 1));
    SceneObject o{&e.mesh, m, ET_MATERIAL_EYE, "eye.frag",
                  {{ET_TEX_IRIS, e.iris.id()}, {ET_TEX_SCLERA, e.sclera.id()}}};
    scene.objects.push_back(o);
    scene.pupilProbes.push_back(glm::vec3(m * glm::vec4(0, 0, float(g.apexZ()), 1)));
  }
}

}  // namespace eyetooth
