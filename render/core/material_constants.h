// The per-draw constants of a part's shading model, from its look group (render/gl/pass_surface.cpp
// uploads them as u_albedo, u_specularAlbedo, ...; the CPU twins read the same struct). Fields a
// group does not have keep these defaults, so one struct serves surface.frag and skin.frag.
#pragma once
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace eyetooth {

class Look;

struct MaterialConstants {
  glm::vec3 albedo{1.0f};          // group.diffuse_albedo, or the skin colour model (albedo_mode = physical)
  bool albedoFromModel = false;    // albedo came from the colour model: an albedo map replaces it
  float specularAlbedo = 1.0f;     // group.specular_albedo
  float specularExponent = 50.0f;  // group.specular_exponent (the first lobe)
  float specularExponent2 = 50.0f; // group.specular_exponent_2 (the second lobe; = the first without one)
  float specularMix = 0.0f;        // group.specular_mix: weight of the second lobe
  float ior = 1.4f;                // group.ior
  int normalSpace = 0;             // group.normal_space (ET_NORMAL_SPACE_*)
  float regionStrength = 0.0f;     // group.region_strength (skin's face regions)
  std::vector<glm::vec3> regionTints;  // per skinRegions() entry, at full strength
};

MaterialConstants materialConstants(const Look& look, const std::string& group);

}  // namespace eyetooth
