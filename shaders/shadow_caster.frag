// Shadow casters: linear view depth, 0..1 over the map's near..far (scene units), so
// orthographic and perspective maps compare and filter alike (common_shadow.glsl).
// ET_SHADOW_ORTHO (directional maps): the orthographic projection's own window depth is that
// linear depth already (its near..far are the map's, GL_DEPTH_CLAMP clamps as below), so the
// shader writes no gl_FragDepth and the early depth test rejects hidden casters' fragments.
// ET_SHADOW_LASHES: lash cards keep only their strands, through the surface pass's own
// hashed alpha test (common_lashes.glsl) at shadow.eyelash_opacity of their coverage, so
// they cast a faint, strand-sized shadow once the receivers' PCF averages the kept texels.
in float vViewDepth;
in vec3 vObjectPos;
in vec2 vUv;
in vec4 vPartData;

uniform vec2 u_depthRange;  // near, far

#ifdef ET_SHADOW_LASHES
#include "common_lashes.glsl"
uniform int u_colorMapMask;  // bit 0: an albedo map whose alpha is the coverage
layout(binding = ET_TEX_ALBEDO) uniform sampler2D u_albedoMap;
#endif

void main() {
#ifdef ET_SHADOW_LASHES
  float threshold = lashHashedThreshold(vObjectPos);
  float coverage = (u_colorMapMask & 1) != 0 ? texture(u_albedoMap, vUv).a
                                             : lashCoverage(vPartData, lashFootprint(vPartData)).coverage;
  if (coverage * shadow.eyelash_opacity < threshold) discard;
#endif
#ifndef ET_SHADOW_ORTHO
  gl_FragDepth = clamp((vViewDepth - u_depthRange.x) / (u_depthRange.y - u_depthRange.x), 0.0, 1.0);
#endif
}
