// Skin's shadow mask (shadow.skin_resolution = half, render/gl/pass_shadow_mask.h): the skin
// drawn at half size, each texel the PCSS visibility of every map (common_shadow.glsl
// beginShadows, the same filter skin.frag runs per pixel at full resolution) and its distance to
// the camera. skin.frag's ET_SHADOW_MASK variant upsamples it (beginShadowsFromMask).
#include "common_shadow.glsl"

in vec3 vWorldPos;
in vec3 vNormal;

uniform vec3 u_cameraPos;

layout(location = 0) out uvec4 outMask;

void main() {
  beginShadows(vWorldPos, vNormal);
  outMask = shadowMaskTexel(distance(u_cameraPos, vWorldPos), vNormal);
}
