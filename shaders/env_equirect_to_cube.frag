// Equirect -> one face of the unfiltered environment cube (render/environment_gpu.cpp).
// 4x4 bilinear samples per cube texel: the map is minified where a cube texel covers
// several map pixels (near the poles, and for maps wider than 4 x the face size).
#include "common_cubemap.glsl"

layout(binding = ET_TEX_SOURCE) uniform sampler2D u_equirect;
uniform int u_face;
uniform float u_size;  // face size in texels

layout(location = 0) out vec4 outColor;

void main() {
  vec3 c = vec3(0.0);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      vec2 st = (floor(gl_FragCoord.xy) + (vec2(i, j) + 0.5) / 4.0) / u_size;
      c += textureLod(u_equirect, equirectUv(cubeFaceDirection(u_face, st)), 0.0).rgb;
    }
  outColor = vec4(c / 16.0, 1.0);
}
