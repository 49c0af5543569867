// Environment lighting lookups for material shaders (spec 1.1, 1.2.1, 1.3.1).
// Textures are bound by EnvironmentGpu::bind() (render/gl/environment_gpu.h) to the
// ET_TEX_ENV_* units; directions are world space, env.rotation and env.intensity
// (2^stops) are applied here, and both return 0 when env.enabled is off.
// Lobes and the k -> level mapping: docs/ENVIRONMENT.md.
#include "common_cubemap.glsl"

layout(binding = ET_TEX_ENV_DIFFUSE) uniform samplerCube u_envDiffuse;
layout(binding = ET_TEX_ENV_SPECULAR) uniform samplerCubeArray u_envSpecular;
layout(binding = ET_TEX_ENV_SOURCE) uniform samplerCube u_envSource;

// World direction -> the environment map's frame (the inverse of env.rotation about +y).
vec3 envLocal(vec3 d) {
  float a = -radians(env.rotation), c = cos(a), s = sin(a);
  return vec3(c * d.x + s * d.z, d.y, -s * d.x + c * d.z);
}

float envScale() { return env.enabled ? exp2(env.intensity) : 0.0; }

// The environment's shadow (docs/SHADOWS.md): the visibility towards its dominant light
// u_envDominant (world), set per fragment by beginShadows() (common_shadow.glsl; 1 without).
// The lookups lose shadow.environment of what comes from that side: diffuse in proportion to
// max(0, n.d), specular to max(0, r.d)^2 (a narrower lobe for the mirror direction).
uniform vec3 u_envDominant;
float g_envVisibility = 1.0;
float envShadow(vec3 dir, float power) {
  return 1.0 - shadow.environment * (1.0 - g_envVisibility) * pow(max(dot(dir, u_envDominant), 0.0), power);
}

// E_d(n) (spec 1.2.1): (1/pi) * integral of L(w) max(0, n.w) dw, i.e. irradiance / pi,
// so a uniform environment of radiance 1 gives 1. D = alpha_d * envDiffuse(n_d).
vec3 envDiffuse(vec3 n) {
  if (!env.enabled) return vec3(0.0);
  return envScale() * envShadow(n, 1.0) * textureLod(u_envDiffuse, envLocal(n), 0.0).rgb;
}

// Prefilter level j (0 = sharpest, k_j = ET_ENV_K_MAX / 2^(j/2)) in direction d (env frame).
vec3 envSpecularLevel(vec3 d, int j) {
  int m = min(j / ET_ENV_SPEC_LEVELS_PER_MIP, ET_ENV_SPEC_MIPS - 1);
  return textureLod(u_envSpecular, vec4(d, float(j - ET_ENV_SPEC_LEVELS_PER_MIP * m)), float(m)).rgb;
}

// E_k(r) (spec 1.3.1) for Blinn-Phong exponent k in [1, ET_ENV_K_MAX]: the environment
// convolved with the normalised Phong lobe ((k/4 + 1) / 2pi) max(0, r.w)^(k/4) around r (the
// half-vector lobe of exponent k is ~ a reflection lobe of exponent k/4). Between the two
// stored levels k0 >= k >= k0/sqrt(2) the blend weight is linear in 1/k: the mixture has the
// lobe's angular variance (1/n), and its peak is at most 3% above the lobe's.
// S = alpha_s * envSpecular(reflect(-v, n_s), k) * F.
vec3 envSpecular(vec3 r, float k) {
  if (!env.enabled) return vec3(0.0);
  k = clamp(k, 1.0, ET_ENV_K_MAX);
  int j0 = min(int(floor(2.0 * log2(ET_ENV_K_MAX / k))), ET_ENV_SPEC_LEVELS - 2);
  float k0 = ET_ENV_K_MAX * exp2(-0.5 * float(j0)), k1 = k0 * 0.70710678;
  float t = clamp((1.0 / k - 1.0 / k0) / (1.0 / k1 - 1.0 / k0), 0.0, 1.0);
  vec3 d = envLocal(r);
  return envScale() * envShadow(r, 2.0) * mix(envSpecularLevel(d, j0), envSpecularLevel(d, j0 + 1), t);
}

// The unfiltered environment radiance in world direction d (backgrounds).
vec3 envRadiance(vec3 d) {
  if (!env.enabled) return vec3(0.0);
  return envScale() * textureLod(u_envSource, envLocal(d), 0.0).rgb;
}
