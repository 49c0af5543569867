#include "render/core/shading_models.h"

#include <sstream>
#include <stdexcept>

namespace eyetooth {

namespace {

// The slots of a hybrid-normal material (spec 1.2.2, 1.4): a colour map, a specular
// albedo map, three per-channel diffuse normal maps and a specular normal map.
const std::vector<TextureSlot>& hybridSlots() {
  static const std::vector<TextureSlot> s = {
      {"albedo", ET_TEX_ALBEDO, "diffuse albedo (sRGB colour map), multiplies the group's diffuse_albedo"},
      {"specular", ET_TEX_SPECULAR_ALBEDO, "specular albedo map (its red channel), multiplies specular_albedo"},
      {"normal_diffuse_r", ET_TEX_NORMAL_DIFFUSE_R, "diffuse normal of the red channel (spec 1.2.2)", TextureFilter::Trilinear},
      {"normal_diffuse_g", ET_TEX_NORMAL_DIFFUSE_G, "diffuse normal of the green channel", TextureFilter::Trilinear},
      {"normal_diffuse_b", ET_TEX_NORMAL_DIFFUSE_B, "diffuse normal of the blue channel", TextureFilter::Trilinear},
      {"normal_specular", ET_TEX_NORMAL_SPECULAR, "specular normal (spec 1.2.2)"},
  };
  return s;
}

// The lash cards take a colour map only; their alpha is their coverage.
std::vector<TextureSlot> albedoSlot(const char* help) { return {{"albedo", ET_TEX_ALBEDO, help}}; }

// The mouth (teeth.frag): the hybrid normal maps the Virtual Light Stage bakes (spec 2) in the
// part's own UVs (tangent space); with them the cylinder blend of spec 1.2.4 is not used.
std::vector<TextureSlot> mouthSlots(const char* albedoHelp) {
  std::vector<TextureSlot> s;
  if (albedoHelp) s.push_back({"albedo", ET_TEX_ALBEDO, albedoHelp});
  for (const TextureSlot& t : hybridSlots())
    if (std::string(t.name).rfind("normal_", 0) == 0) s.push_back(t);
  return s;
}

// The eyeball's parts: the iris's baked diffuse normal (the eye is shaded as one, so every part of
// an eye takes its eye's map).
std::vector<TextureSlot> irisSlots() {
  return {{"normal_iris", ET_TEX_IRIS_NORMAL,
           "the iris's diffuse normal seen through the cornea (Virtual Light Stage, spec 1.5 and 2), eye frame, polar "
           "layout u = angle, t = pupil to limbus; the caustic blend then moves it towards the concave normal",
           TextureFilter::Shader}};
}

std::vector<ShadingModelInfo> makeRegistry() {
  using M = ShadingModel;
  const std::vector<TextureSlot> none;
  return {
      {M::Generic, "generic", ET_MATERIAL_GENERIC, "surface.frag", false, "surface", hybridSlots(), BlendMode::Opaque,
       "cpuReference (render/core/cpu_reference.h)", {0.6f, 0.6f, 0.6f},
       "the spec's soft terminator + normalized Blinn-Phong with hybrid normals (1.2-1.3); the reference sphere"},
      {M::Sclera, "sclera", ET_MATERIAL_SCLERA, "eye.frag", true, "sclera", irisSlots(), BlendMode::Opaque,
       "traceToIris (render/core/eye_model.h)", {0.2f, 0.5f, 1.0f},
       "eyeball (spec 1.5): sclera scattering blend, conjunctiva bump, analytic cornea and iris in the eye's frame", false, false},
      {M::Teeth, "teeth", ET_MATERIAL_TEETH, "teeth.frag", true, "teeth", mouthSlots(nullptr), BlendMode::Opaque,
       "fitCylinder (render/core/teeth_model.h)", {1.0f, 1.0f, 0.6f},
       "enamel and dentin (spec 1.6) with diffuse normals from the fitted cylinder (1.2.4)"},
      {M::Gums, "gums", ET_MATERIAL_GUMS, "teeth.frag", true, "gums",
       mouthSlots("diffuse albedo (sRGB colour map), multiplies gums.color / tongue.diffuse_albedo"), BlendMode::Opaque,
       "", {1.0f, 0.3f, 0.3f},
       "wet gingiva with the teeth's cylinder blend (spec 1.2.4); a gums part's tongue island shades as tongue"},
      {M::Skin, "skin", ET_MATERIAL_SKIN, "skin.frag", false, "skin", hybridSlots(), BlendMode::Opaque,
       "shadeSkinPoint (render/core/cpu_reference.h)", {0.6f, 0.4f, 0.3f},
       "skin (spec 1.4): hybrid normal maps, soft terminator, two Blinn-Phong lobes; melanin/haemoglobin colour "
       "with face regions (docs/SKIN.md); never receives SSAO"},
      {M::Iris, "iris", ET_MATERIAL_IRIS, "eye.frag", true, "iris", irisSlots(), BlendMode::Opaque,
       "traceToIris (render/core/eye_model.h)", {0.1f, 0.8f, 0.6f},
       "the iris seen through the cornea (spec 1.5); a loaded iris mesh shades in its eye's frame", false, false},
      {M::Cornea, "cornea", ET_MATERIAL_CORNEA, "eye.frag", true, "cornea", irisSlots(), BlendMode::Opaque,
       "traceToIris (render/core/eye_model.h)", {0.7f, 0.9f, 1.0f},
       "the corneal shell: tear-film reflection over the refracted iris (spec 1.5)", false, false},
      {M::Tongue, "tongue", ET_MATERIAL_TONGUE, "teeth.frag", true, "tongue",
       mouthSlots("diffuse albedo (sRGB colour map), multiplies tongue.diffuse_albedo"), BlendMode::Opaque, "",
       {0.9f, 0.4f, 0.6f}, "wet tongue tissue, its own colour, with the teeth's scattering blend (spec 1.2.4)"},
      {M::Eyelashes, "eyelashes", ET_MATERIAL_EYELASHES, "eyelashes.frag", false, "eyelashes",
       albedoSlot("lash colour (sRGB, multiplies eyelashes.diffuse_albedo) and coverage (alpha); without it the "
                  "strands are procedural"),
       BlendMode::Opaque, "", {0.3f, 0.3f, 0.3f},
       "dark, slightly specular strands on the lash cards, hashed alpha tested (docs/SMALL_PARTS.md); never in the AO "
       "mask"},
      {M::EyeOcclusion, "eye_occlusion", ET_MATERIAL_EYE_OCCLUSION, "eye_occlusion.frag", false, "eye_occlusion", none,
       BlendMode::Multiply, "", {0.5f, 0.2f, 0.5f},
       "soft multiplicative darkening of the eye towards the lids and corners (a shell over the eye)", true},
      {M::TearFilm, "tear_film", ET_MATERIAL_TEAR_FILM, "tear_film.frag", false, "tear_film", none, BlendMode::Add, "",
       {0.8f, 1.0f, 1.0f}, "thin wet layer along the lid margin: specular only, no diffuse"},
      {M::Hidden, "hidden", ET_MATERIAL_HIDDEN, "", false, "", none, BlendMode::None, "", {0.0f, 0.0f, 0.0f},
       "not drawn (helper geometry, blend meshes)"},
  };
}

}  // namespace

const std::vector<ShadingModelInfo>& shadingModels() {
  static const std::vector<ShadingModelInfo> r = makeRegistry();
  return r;
}

const ShadingModelInfo& shadingModelInfo(ShadingModel m) {
  for (const auto& i : shadingModels())
    if (i.model == m) return i;
  throw std::logic_error("shading model " + std::to_string(int(m)) + " is not in the registry");
}

std::optional<ShadingModel> findShadingModel(std::string_view name) {
  for (const auto& i : shadingModels())
    if (name == i.name) return i.model;
  return std::nullopt;
}

std::vector<std::string> shadingModelNames() {
  std::vector<std::string> n;
  for (const auto& i : shadingModels()) n.push_back(i.name);
  return n;
}

const ShadingModelInfo* shadingModelForMaterialId(int id) {
  for (const auto& i : shadingModels())
    if (i.materialId == id) return &i;
  return nullptr;
}

const TextureSlot* findTextureSlot(ShadingModel model, std::string_view slot) {
  for (const auto& s : shadingModelInfo(model).slots)
    if (slot == s.name) return &s;
  return nullptr;
}

std::string shadingModelGlslDeclarations() {
  std::ostringstream o;
  o << "// Generated from the shading-model registry (render/core/shading_models.cpp).\n";
  o << "bool receivesAo(int material) {\n  return false";
  for (const auto& i : shadingModels())
    if (i.receivesAo) o << " || material == " << i.materialId;
  o << ";\n}\n";
  o << "vec3 maskColor(int material) {\n";
  for (const auto& i : shadingModels())
    o << "  if (material == " << i.materialId << ") return vec3(" << i.maskColor.r << ", " << i.maskColor.g << ", "
      << i.maskColor.b << ");  // " << i.name << "\n";
  o << "  return vec3(0.0);\n}\n";
  return o.str();
}

}  // namespace eyetooth
