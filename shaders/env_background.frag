// Background pass (render/gl/pass_background.cpp): what is seen behind the scene, written
// where the depth buffer is still 1 (the triangle lies at depth 1: post_fullscreen.vert's
// ET_FULLSCREEN_FAR, depth-tested LEQUAL, so covered pixels never run this shader). background.mode: the environment, the blurred
// environment (E_k at ET_BACKGROUND_BLUR_K), or background.color; background.color also
// when env.enabled is off. Alpha 0 marks background pixels.
#include "common_env.glsl"

in vec2 vUv;
uniform mat4 u_invViewProj;

layout(location = 0) out vec4 outLinear;

void main() {
  vec4 a = u_invViewProj * vec4(vUv * 2.0 - 1.0, -1.0, 1.0);
  vec4 b = u_invViewProj * vec4(vUv * 2.0 - 1.0, 1.0, 1.0);
  vec3 dir = normalize(b.xyz / b.w - a.xyz / a.w);
  vec3 c = background.color;
  if (env.enabled && background.mode == BACKGROUND_MODE_ENVIRONMENT) c = envRadiance(dir);
  if (env.enabled && background.mode == BACKGROUND_MODE_BLURRED) c = envSpecular(dir, ET_BACKGROUND_BLUR_K);
  outLinear = vec4(c, 0.0);
}
