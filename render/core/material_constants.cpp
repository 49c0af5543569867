#include "render/core/material_constants.h"

#include <map>
#include <optional>

#include "render/core/params.h"
#include "render/core/skin_color.h"

namespace eyetooth {

MaterialConstants materialConstants(const Look& look, const std::string& group) {
  struct Ids { std::optional<P> albedo, mode, specAlbedo, k, k2, mix, ior, space, regions; };
  static const std::map<std::string, Ids> ids = [] {
    std::map<std::string, Ids> m;
    for (const std::string& g : paramGroups())
      m[g] = {findParam(g + ".diffuse_albedo"),    findParam(g + ".albedo_mode"),
              findParam(g + ".specular_albedo"),   findParam(g + ".specular_exponent"),
              findParam(g + ".specular_exponent_2"), findParam(g + ".specular_mix"),
              findParam(g + ".ior"),               findParam(g + ".normal_space"),
              findParam(g + ".region_strength")};
    return m;
  }();
  MaterialConstants c;
  const auto it = ids.find(group);
  if (it == ids.end()) return c;
  const Ids& i = it->second;
  if (i.albedo) c.albedo = look.v3(*i.albedo);
  // albedo_mode option 0 = physical: the skin colour model (render/core/skin_color.h).
  if (i.mode && look.i(*i.mode) == 0) {
    const SkinPigments pigments = skinPigments(look);
    c.albedo = glm::vec3(skinAlbedo(pigments));
    c.albedoFromModel = true;
    if (i.regions) {
      c.regionStrength = look.f(*i.regions);
      c.regionTints = skinRegionTints(pigments);
    }
  }
  if (i.specAlbedo) c.specularAlbedo = look.f(*i.specAlbedo);
  if (i.k) c.specularExponent = c.specularExponent2 = look.f(*i.k);
  if (i.k2) c.specularExponent2 = look.f(*i.k2);
  if (i.mix) c.specularMix = look.f(*i.mix);
  if (i.ior) c.ior = look.f(*i.ior);
  if (i.space) c.normalSpace = look.i(*i.space);
  return c;
}

}  // namespace eyetooth
