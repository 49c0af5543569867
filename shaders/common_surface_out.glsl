// The surface pass's outputs (FrameTargets: linear, diffuse, specular,
// normalMaterial) and the debug views of shading.debug_view. Every material
// shader ends with writeSurface().
#include "common_shadow.glsl"

layout(location = 0) out vec4 outLinear;
layout(location = 1) out vec4 outDiffuse;
layout(location = 2) out vec4 outSpecular;
layout(location = 3) out vec4 outNormalMaterial;  // xyz world normal, w material id (ET_MATERIAL_*)

void writeSurface(vec3 diffuse, vec3 specular, vec3 normal, int material) {
  vec3 c = diffuse + specular;
  if (shading.debug_view == SHADING_DEBUG_VIEW_DIFFUSE) c = diffuse;
  if (shading.debug_view == SHADING_DEBUG_VIEW_SPECULAR) c = specular;
  if (shading.debug_view == SHADING_DEBUG_VIEW_NORMALS) c = 0.5 + 0.5 * normal;
  if (shading.debug_view == SHADING_DEBUG_VIEW_SHADOWS) {
    float lights = g_visibility[0] * g_visibility[1] * g_visibility[2] * g_visibility[3];
    c = vec3(lights, lights, g_visibility[ET_SHADOW_ENV]);
  }
  outLinear = vec4(c, 1.0);
  outDiffuse = vec4(diffuse, 1.0);
  outSpecular = vec4(specular, 1.0);
  outNormalMaterial = vec4(normal, float(material));
}
