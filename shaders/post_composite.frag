// Composite (spec 1.2.3): the shaded colour times the AO term, except on skin and
// the background, whose pixels pass through unchanged. Debug views ao / mask.
#include "common_materials.glsl"
in vec2 vUv;
layout(binding = ET_TEX_SOURCE) uniform sampler2D u_source;
layout(binding = ET_TEX_AO) uniform sampler2D u_ao;
layout(binding = ET_TEX_NORMAL_MATERIAL) uniform sampler2D u_normalMaterial;
layout(location = 0) out vec4 outLinear;

void main() {
  ivec2 px = ivec2(gl_FragCoord.xy);
  vec4 src = texelFetch(u_source, px, 0);
  int material = int(texelFetch(u_normalMaterial, px, 0).w + 0.5);
  float a = texelFetch(u_ao, px, 0).r;
  bool receives = receivesAo(material);
  if (shading.debug_view == SHADING_DEBUG_VIEW_AO) { outLinear = vec4(vec3(receives ? a : 1.0), src.a); return; }
  if (shading.debug_view == SHADING_DEBUG_VIEW_MASK) {
    outLinear = vec4(receives ? maskColor(material) : 0.25 * maskColor(material), src.a);
    return;
  }
  // Passing src through untouched (not × 1.0) keeps skin and background bit-identical;
  // data views (normals, hit points) are never darkened.
  outLinear = receives && !debugViewIsData() ? vec4(src.rgb * a, src.a) : src;
}
