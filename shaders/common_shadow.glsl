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
#elif defined(ET_SHADOW_MASK_TEXELS)
// Skin's shadow mask (shadow_mask.frag): half the filter's taps per texel. Each pixel blends
// about 2.6 texels' worth of the mask (1 / sum of the squared bilinear weights, its rotations
// differing), so its penumbra averages ~30 taps against the per-pixel filter's 24.
const int kShadowBlockerTaps = ET_SHADOW_BLOCKER_TAPS;
const int kShadowFilterTaps = ET_SHADOW_MASK_FILTER_TAPS;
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

// shadow.skin_resolution = half (render/gl/pass_shadow_mask.h): the mask pass draws the skin at
// half size and stores, per texel, what beginShadows() found there and what the upsample compares:
// the distance to the camera (scene units) and the geometric normal. Visibilities as 16-bit
// unorms (maps 0-1, 2-3, 4), the normal octahedral in 2 × 8 bits beside map 4's.
vec2 octEncode(vec3 n) {
  n /= abs(n.x) + abs(n.y) + abs(n.z);
  vec2 o = n.z >= 0.0 ? n.xy : (1.0 - abs(n.yx)) * vec2(n.x >= 0.0 ? 1.0 : -1.0, n.y >= 0.0 ? 1.0 : -1.0);
  return 0.5 + 0.5 * o;
}

vec3 octDecode(vec2 e) {
  vec2 o = 2.0 * e - 1.0;
  vec3 n = vec3(o, 1.0 - abs(o.x) - abs(o.y));
  float t = max(-n.z, 0.0);
  n.xy += vec2(n.x >= 0.0 ? -t : t, n.y >= 0.0 ? -t : t);
  return normalize(n);
}

uvec4 shadowMaskTexel(float dist, vec3 ng) {
  uint oct = packUnorm4x8(vec4(octEncode(normalize(ng)), 0.0, 0.0)) & 0xFFFFu;
  return uvec4(packUnorm2x16(vec2(g_visibility[0], g_visibility[1])),
               packUnorm2x16(vec2(g_visibility[2], g_visibility[3])),
               (packUnorm2x16(vec2(g_visibility[4], 0.0)) & 0xFFFFu) | (oct << 16), floatBitsToUint(dist));
}

#ifdef ET_SHADOW_MASK
layout(binding = ET_TEX_SHADOW_MASK) uniform usampler2D u_shadowMask;

// Instead of beginShadows(), for skin.frag's ET_SHADOW_MASK variant: the visibilities of this
// pixel from the four mask texels around it (texel (i, j) was drawn at the full-size point
// (2i + 1, 2j + 1): a bilinear upsample), each weighted by how close its distance to the camera
// is to this pixel's `dist` (relative, exp(-200 |dz| / z): 0.5 % of the distance, 2.4 mm at the
// default 470 mm, divides the weight by e, as the AO's upsample) and by its geometric normal's
// agreement with `ng` (max(0, n.n')^8: 45 degrees apart weigh 0.06), so a pixel on the nose
// never takes the cheek's shadow behind it, nor a lid's rim the fold's beside it. No texel of
// this surface near (a sliver of skin thinner than a texel; the mask's clear: distance 0): the
// closest texel, lit when none is a surface at all.
void beginShadowsFromMask(float dist, vec3 ng) {
  ng = normalize(ng);
  vec2 t = gl_FragCoord.xy * 0.5 - 0.5;
  ivec2 base = ivec2(floor(t));
  vec2 f = t - vec2(base);
  ivec2 last = textureSize(u_shadowMask, 0) - 1;
  vec2 sum01 = vec2(0.0), sum23 = vec2(0.0), best01 = vec2(1.0), best23 = vec2(1.0);
  float sum4 = 0.0, best4 = 1.0, weight = 0.0, bestWeight = 0.0;
  for (int k = 0; k < 4; ++k) {
    ivec2 o = ivec2(k & 1, k >> 1);
    uvec4 g = texelFetch(u_shadowMask, clamp(base + o, ivec2(0), last), 0);
    vec2 b = mix(1.0 - f, f, vec2(o));
    float c = max(dot(octDecode(unpackUnorm4x8(g.z >> 16).xy), ng), 0.0);
    c *= c;
    c *= c;
    float wg = exp(-200.0 * abs(uintBitsToFloat(g.w) - dist) / max(dist, 1e-6)) * c * c;
    float w = b.x * b.y * wg;
    vec2 v01 = unpackUnorm2x16(g.x), v23 = unpackUnorm2x16(g.y);
    float v4 = unpackUnorm2x16(g.z & 0xFFFFu).x;
    sum01 += w * v01;
    sum23 += w * v23;
    sum4 += w * v4;
    weight += w;
    if (wg > bestWeight) { bestWeight = wg; best01 = v01; best23 = v23; best4 = v4; }
  }
  bool blend = weight > 1e-3;
  vec2 v01 = blend ? sum01 / weight : best01, v23 = blend ? sum23 / weight : best23;
  float v4 = blend ? sum4 / weight : best4;
  g_visibility = float[ET_SHADOW_MAPS](v01.x, v01.y, v23.x, v23.y, v4);
  g_envVisibility = g_visibility[ET_SHADOW_ENV];
}
#endif
