// Exposure (stops), tone map (post.tonemap) and sRGB encoding for 8-bit output.
// CPU twin: shading::filmic, shading::srgbEncode in render/core/shading.h. Data debug views
// (normals, AO, mask, hit points) are shown as they are: only sRGB-encoded.
#include "common_materials.glsl"
in vec2 vUv;
uniform sampler2D u_source;
layout(location = 0) out vec4 outDisplay;

// ACES filmic curve fit (Narkowicz 2015).
vec3 filmic(vec3 x) {
  x = max(x, vec3(0.0));
  return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

vec3 srgbEncode(vec3 x) {
  x = clamp(x, 0.0, 1.0);
  return mix(12.92 * x, 1.055 * pow(x, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, x));
}

void main() {
  vec4 src = texelFetch(u_source, ivec2(gl_FragCoord.xy), 0);
  vec3 c = debugViewIsData() ? src.rgb : src.rgb * exp2(post.exposure);
  // Never let a NaN or Inf reach a file: they would poison filters and compositing downstream.
  if (any(isnan(c)) || any(isinf(c))) c = vec3(0.0);
  if (post.tonemap == POST_TONEMAP_FILMIC && !debugViewIsData()) c = filmic(c);
  outDisplay = vec4(srgbEncode(c), 1.0);
}
