// Shadow visibility from the shadow maps (render/gl/pass_shadow.cpp, docs/SHADOWS.md).
// Percentage-closer soft shadows (Fernando 2005): a blocker search gives the mean occluder
// depth z_b, the penumbra w = (z_r - z_b) tan(alpha) (directional, alpha the source's angular
// radius) or R_s (z_r - z_b) / z_b (point, source radius R_s), then percentage-closer
// filtering over w with a Poisson disk rotated per pixel (interleaved gradient noise,
// Jimenez 2014), each tap a hardware 2x2 bilinear compare. Biases, in texels at the receiver:
// a normal offset along n_g scaled by sin(theta) (Holbert 2011), a constant depth bias, and the
// receiver-plane depth slope from n_g (Isidoro 2006), so a tilted receiver compares each tap
// against its own plane. Maps hold linear view depth, 0..1 over each map's near..far.
#include "common_env.glsl"

layout(binding = ET_TEX_SHADOW) uniform sampler2DArrayShadow u_shadowCompare;
layout(binding = ET_TEX_SHADOW_DEPTH) uniform sampler2DArray u_shadowDepth;
layout(binding = ET_TEX_SHADOW_ENV) uniform sampler2DShadow u_shadowEnvCompare;
layout(binding = ET_TEX_SHADOW_ENV_DEPTH) uniform sampler2D u_shadowEnvDepth;

uniform mat4 u_shadowView[ET_SHADOW_MAPS];   // world -> light view (rigid; looks down -z)
uniform vec4 u_shadowFrame[ET_SHADOW_MAPS];  // x: map on (1) or off (0), y: perspective, z: near, w: far (scene units)
uniform vec4 u_shadowSource[ET_SHADOW_MAPS]; // x: ortho half-extent | tan(half fov), y: source size, z: map texels

// Visibility of each light (index i = light i) and of the environment's dominant
// direction (ET_SHADOW_ENV) at this fragment; 1 until beginShadows() runs.
// The maps this program reads, bit i for map i: a compile-time set, because llvmpipe executes
// both sides of every branch, so a map that is off but only skipped by its uniform still costs
// its whole PCSS (a third of the skin's time with one light, docs/PERFORMANCE.md). The surface
// pass compiles one variant per set of maps that are on (ShadowMaps::activeMask()); without
// the define every map is read and the uniforms decide.
#ifndef ET_SHADOW_MAPS_ON
#define ET_SHADOW_MAPS_ON ((1 << ET_SHADOW_MAPS) - 1)
#endif

// shadow.quality = fast: a variant (ET_SHADOW_FAST, compiled as above) that takes the first taps
// of the same disk, for the editor's interaction frames.
#ifdef ET_SHADOW_FAST
const int kShadowBlockerTaps = ET_SHADOW_FAST_BLOCKER_TAPS;
const int kShadowFilterTaps = ET_SHADOW_FAST_FILTER_TAPS;
#else
const int kShadowBlockerTaps = ET_SHADOW_BLOCKER_TAPS;
const int kShadowFilterTaps = ET_SHADOW_FILTER_TAPS;
#endif

float g_visibility[ET_SHADOW_MAPS] = float[ET_SHADOW_MAPS](1.0, 1.0, 1.0, 1.0, 1.0);

const vec2 kShadowDisk[ET_SHADOW_FILTER_TAPS] = vec2[ET_SHADOW_FILTER_TAPS](
    vec2(0.3320, 0.4622), vec2(-0.6023, -0.7722), vec2(0.5223, -0.6518), vec2(-0.8623, 0.4056),
    vec2(0.9814, -0.0511), vec2(-0.2493, 0.9536), vec2(-0.1495, -0.1520), vec2(-0.9473, -0.1730),
    vec2(-0.0301, -0.9507), vec2(-0.3158, 0.4051), vec2(0.4616, -0.1148), vec2(0.7313, 0.6611),
    vec2(-0.2255, -0.5766), vec2(0.3645, 0.9055), vec2(-0.6048, 0.0766), vec2(0.1372, -0.4216),
    vec2(0.1309, 0.1296), vec2(-0.6141, 0.7635), vec2(0.6704, 0.2169), vec2(-0.4803, -0.2515),
    vec2(0.7497, -0.3609), vec2(0.0123, 0.6410), vec2(-0.7114, -0.4896), vec2(0.2254, -0.6806));

// Largest PCSS kernel radius, texels (wider penumbrae are clipped to it).
const float kShadowMaxRadiusTexels = 24.0;
// Smallest PCF radius, texels: hard edges still cover a few texels (no stair steps), and the
// hashed, texel-sized pattern of lash strands (shadow.eyelash_opacity) averages to a faint shade.
const float kShadowMinRadiusTexels = 2.0;

float shadowDepthAt(int i, vec2 uv) {
  return i == ET_SHADOW_ENV ? textureLod(u_shadowEnvDepth, uv, 0.0).r
                            : textureLod(u_shadowDepth, vec3(uv, float(i)), 0.0).r;
}

float shadowCompareAt(int i, vec2 uv, float ref) {
  return i == ET_SHADOW_ENV ? textureGrad(u_shadowEnvCompare, vec3(uv, ref), vec2(0.0), vec2(0.0))
                            : textureGrad(u_shadowCompare, vec4(uv, float(i), ref), vec2(0.0), vec2(0.0));
}

// Visibility in [0,1] of map i at world point p with geometric normal ng; rot = (cos, sin)
// of the disk's rotation at this pixel.
float shadowVisibility(int i, vec3 p, vec3 ng, vec2 rot) {
  vec4 frame = u_shadowFrame[i], src = u_shadowSource[i];
  bool persp = frame.y > 0.5;
  float near = frame.z, range = frame.w - frame.z, texels = src.z;
  vec3 q = (u_shadowView[i] * vec4(p, 1.0)).xyz;
  vec3 n = mat3(u_shadowView[i]) * ng;
  vec3 toLight = persp ? normalize(-q) : vec3(0.0, 0.0, 1.0);
  float cosT = dot(n, toLight);
  float texel = 2.0 * src.x * (persp ? max(-q.z, 1e-6) : 1.0) / texels;  // world size of a texel here
  q += n * (shadow.normal_offset * texel * sqrt(max(0.0, 1.0 - cosT * cosT)));
  float depth = max(-q.z, 1e-6);
  float halfExtent = persp ? src.x * depth : src.x;
  vec2 uv = 0.5 + 0.5 * q.xy / halfExtent;
  float zr = (depth - near) / range;
  // Outside the map (nothing was rendered there): unshadowed.
  if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0))) || zr > 1.0) return 1.0;
  // Receiver plane: view depth rises by n.xy / n.z per unit of x, y; per unit of uv, 2 halfExtent.
  float nz = n.z >= 0.0 ? max(n.z, 0.02) : min(n.z, -0.02);
  vec2 slope = n.xy / nz * (2.0 * halfExtent / range);
  float bias = shadow.bias * texel / range;
  float uvTexel = 1.0 / texels;

  // Blocker search over the widest penumbra a blocker between the near plane and p could cast.
  float searchWorld = persp ? src.y * (depth - near) / near : src.y * (depth - near);
  float searchR = clamp(searchWorld / (2.0 * halfExtent), 1.5 * uvTexel, kShadowMaxRadiusTexels * uvTexel);
  float blockers = 0.0, sumDepth = 0.0;
  for (int t = 0; t < kShadowBlockerTaps; ++t) {
    vec2 o = searchR * vec2(rot.x * kShadowDisk[t].x - rot.y * kShadowDisk[t].y,
                            rot.y * kShadowDisk[t].x + rot.x * kShadowDisk[t].y);
    float d = shadowDepthAt(i, uv + o);
    if (d < zr + dot(slope, o) - bias) { blockers += 1.0; sumDepth += d; }
  }
  if (blockers == 0.0) return 1.0;
  float zb = near + range * sumDepth / blockers;
  float penumbra = persp ? src.y * (depth - zb) / max(zb, 1e-6) : src.y * (depth - zb);
  float filterR = clamp(penumbra / (2.0 * halfExtent), kShadowMinRadiusTexels * uvTexel, kShadowMaxRadiusTexels * uvTexel);
  float lit = 0.0;
  for (int t = 0; t < kShadowFilterTaps; ++t) {
    vec2 o = filterR * vec2(rot.x * kShadowDisk[t].x - rot.y * kShadowDisk[t].y,
                            rot.y * kShadowDisk[t].x + rot.x * kShadowDisk[t].y);
    lit += shadowCompareAt(i, uv + o, zr + dot(slope, o) - bias);
  }
  // Surfaces turned away from the light shadow themselves: past the terminator the shading
  // model's own falloff (the soft terminator's tail, spec 1.2.1) decides, not the map.
  return mix(1.0, lit / float(kShadowFilterTaps), smoothstep(0.0, 0.15, cosT));
}

// Every material shader calls this first, with its world position and geometric normal:
// lightSample() and the environment lookups then apply the visibilities.
void beginShadows(vec3 p, vec3 ng) {
  float a = 6.2831853 * fract(52.9829189 * fract(dot(gl_FragCoord.xy, vec2(0.06711056, 0.00583715))));
  vec2 rot = vec2(cos(a), sin(a));
  ng = normalize(ng);
  for (int i = 0; i < ET_SHADOW_MAPS; ++i)
    g_visibility[i] = ((ET_SHADOW_MAPS_ON >> i) & 1) != 0 && u_shadowFrame[i].x > 0.5 ? shadowVisibility(i, p, ng, rot) : 1.0;
  g_envVisibility = g_visibility[ET_SHADOW_ENV];
}
