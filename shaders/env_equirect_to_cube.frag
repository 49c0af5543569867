// Equirect -> one face of the unfiltered environment cube (render/gl/environment_gpu.cpp).
// u_samples^2 bilinear samples per cube texel (2 when a cube texel is about one map pixel at
// the equator, 4 for wider maps): the map is minified where a cube texel covers several map
// pixels (near the poles, and for maps wider than 4 x the face size).
#include "common_cubemap.glsl"

layout(binding = ET_TEX_SOURCE) uniform sampler2D u_equirect;
uniform int u_face;
uniform float u_size;  // face size in texels
uniform int u_samples; // per axis

layout(location = 0) out vec4 outColor;

void main() {
  vec3 c = vec3(0.0);
  float n = float(u_samples);
  for (int j = 0; j < u_samples; ++j)
    for (int i = 0; i < u_samples; ++i) {
      vec2 st = (floor(gl_FragCoord.xy) + (vec2(i, j) + 0.5) / n) / u_size;
      c += textureLod(u_equirect, equirectUv(cubeFaceDirection(u_face, st)), 0.0).rgb;
    }
  outColor = vec4(c / (n * n), 1.0);
}
