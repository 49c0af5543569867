// [THE SHADING-MODEL REGISTRY] — every shading model is declared once, in
// shading_models.cpp: its name, material id, fragment shader, whether it receives
// SSAO, its look-parameter group, its texture slots, its blend mode and CPU twin.
// The material AOV ids, the AO mask and the mask debug colours (generated GLSL),
// the part mapping, `eyetooth scene show`, the editor's Parts panel and the docs
// table all derive from it. Adding a shading model: one entry here, an id in
// shaders/common_constants.h, and its shader.
#pragma once
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "shaders/common_constants.h"

namespace eyetooth {

enum class ShadingModel : int {
  Generic = ET_MATERIAL_GENERIC,
  Sclera = ET_MATERIAL_SCLERA,
  Teeth = ET_MATERIAL_TEETH,
  Gums = ET_MATERIAL_GUMS,
  Skin = ET_MATERIAL_SKIN,
  Iris = ET_MATERIAL_IRIS,
  Cornea = ET_MATERIAL_CORNEA,
  Tongue = ET_MATERIAL_TONGUE,
  Eyelashes = ET_MATERIAL_EYELASHES,
  EyeOcclusion = ET_MATERIAL_EYE_OCCLUSION,
  TearFilm = ET_MATERIAL_TEAR_FILM,
  Hidden = ET_MATERIAL_HIDDEN,
};

// How a part's colour reaches the frame. Opaque parts write every target and depth;
// overlays are drawn after them, test depth without writing it, and change only the
// radiance (never the normal/material target, so the AO mask and AOV keep the surface below).
enum class BlendMode {
  Opaque,
  Multiply,  // linear *= the shader's output (soft occlusion shells)
  Add,       // linear += the shader's output (specular-only wet layers)
  None,      // never drawn
};

// How a slot's texture is filtered.
enum class TextureFilter {
  Look,       // trilinear with the hardware's anisotropy at shading.texture_anisotropy
  Trilinear,  // a smooth map (the diffuse normals: subsurface scattering blurs them, spec 1.2.2,
              // Ma et al. 2007): anisotropy changes nothing visible in it, and llvmpipe's
              // anisotropic path costs ~9 ms a map at 1280x720 (docs/PERFORMANCE.md)
  Shader,     // the model's shader filters it anisotropically itself (eye.frag's textureAniso for
              // the polar iris maps, ET_IRIS_ANISO_PROBES): no hardware anisotropy
};

// A texture a part of this model can take: its name in presets and the editor, and its unit.
struct TextureSlot {
  const char* name;  // "albedo", "normal_diffuse_r", ...
  int unit;          // ET_TEX_*
  const char* help;
  TextureFilter filter = TextureFilter::Look;
};

struct ShadingModelInfo {
  ShadingModel model;
  const char* name;           // "skin": preset key value, CLI, docs
  int materialId;             // ET_MATERIAL_*: the material AOV value
  const char* shader;         // fragment shader in shaders/
  bool receivesAo;            // spec 1.2.3/1.4: eyes and mouth yes, skin never
  const char* group;          // look-parameter group with its constants ("" none)
  std::vector<TextureSlot> slots;
  BlendMode blend;
  const char* cpuTwin;        // CPU reference of the shading ("" none)
  glm::vec3 maskColor;        // shading.debug_view = mask
  const char* help;
  bool overEyesOnly = false;  // overlays: applied only where an eyeball part (eye >= 0) is below (stencil)
  // Opaque parts: drawn into the shadow maps. Not the eyeball's parts: their meshes only
  // carry the analytic eye (a loaded iris shell or corneal bulge would shadow the eye it
  // stands for), and they sit behind the lids, which cast onto them.
  bool castsShadow = true;
};

// Every model, in material-id order.
const std::vector<ShadingModelInfo>& shadingModels();
const ShadingModelInfo& shadingModelInfo(ShadingModel m);
std::optional<ShadingModel> findShadingModel(std::string_view name);
std::vector<std::string> shadingModelNames();
// The info for a material id; null for ET_MATERIAL_NONE or an unknown id.
const ShadingModelInfo* shadingModelForMaterialId(int id);
// The slot of `model` named `slot`; null when the model has no such slot.
const TextureSlot* findTextureSlot(ShadingModel model, std::string_view slot);

// GLSL generated from the registry, prepended to every shader after the look uniforms:
// receivesAo(int material) and maskColor(int material).
std::string shadingModelGlslDeclarations();

}  // namespace eyetooth
