// Horizon-based screen-space ambient occlusion (after Bavoil & Sainz 2008,
// "Image-Space Horizon-Based Ambient Occlusion", with the normal-oriented
// horizon of HBAO+): for ao.directions screen directions, march ao.steps
// samples within ao.radius (scene units) and take the highest elevation of
// the depth buffer above the tangent plane, sin(h) = n·(s − p)/|s − p|,
// attenuated by 1 − (d/R)². occlusion = mean over directions of
// max(0, sin h − ao.bias) / (1 − ao.bias); AO = max(0, 1 − intensity · occlusion).
// A flat open surface gives AO = 1; a crease gives less, and less as it narrows.
// Materials that receive no AO (skin, the background: receivesAo, the composite's mask) are
// never marched: 1 (llvmpipe skips whole blocks of them, most of a face's pixels).
// At ao.resolution = half each output texel stands for the 2x2 block of full-size
// pixels whose top-left pixel it shades (post_ao_blur.frag upsamples it); the march
// still steps through the full-size depth buffer.
// Output: the estimate beside what post_ao_blur.frag weighs each texel by, so that each of its
// taps is one fetch (it was three, and a depth's reconstruction): R = AO (float bits), G = view
// depth of the texel's full-size pixel (float bits), B, A = its normalMaterial as stored
// (RGBA16F: two packHalf2x16, exact).
in vec2 vUv;
layout(binding = ET_TEX_DEPTH) uniform sampler2D u_depth;
layout(binding = ET_TEX_NORMAL_MATERIAL) uniform sampler2D u_normalMaterial;
uniform mat4 u_projection;
uniform mat4 u_invProjection;
uniform mat4 u_view;
uniform int u_aoScale;  // full-size pixels per output texel along each axis (1 or 2)
layout(location = 0) out uvec4 outAo;

vec3 viewPosition(ivec2 px) {
  vec2 size = vec2(textureSize(u_depth, 0));
  float d = texelFetch(u_depth, px, 0).r;
  vec4 ndc = vec4((vec2(px) + 0.5) / size * 2.0 - 1.0, d * 2.0 - 1.0, 1.0);
  vec4 v = u_invProjection * ndc;
  return v.xyz / v.w;
}

// Interleaved gradient noise (Jimenez 2014): a per-pixel rotation, stable per frame.
float ign(vec2 p) { return fract(52.9829189 * fract(dot(p, vec2(0.06711056, 0.00583715)))); }

// The output: AO `a` of the texel whose full-size pixel has normalMaterial `nm`, window depth `depth`.
void emit(float a, vec4 nm, float depth) {
  vec4 v = u_invProjection * vec4(0.0, 0.0, depth * 2.0 - 1.0, 1.0);
  outAo = uvec4(floatBitsToUint(a), floatBitsToUint(-v.z / v.w), packHalf2x16(nm.xy), packHalf2x16(nm.zw));
}

void main() {
  ivec2 size = textureSize(u_depth, 0);
  ivec2 px = min(ivec2(gl_FragCoord.xy) * u_aoScale, size - 1);
  vec4 nm = texelFetch(u_normalMaterial, px, 0);
  float depth = texelFetch(u_depth, px, 0).r;
  if (depth >= 1.0 || !receivesAo(int(nm.w + 0.5))) { emit(1.0, nm, depth); return; }
  vec3 p = viewPosition(px);
  vec3 n = normalize(mat3(u_view) * nm.xyz);
  // the search radius in pixels at this depth
  float radiusPx = ao.radius * u_projection[1][1] * 0.5 * float(size.y) / max(-p.z, 1e-6);
  radiusPx = min(radiusPx, 0.25 * float(size.y));
  if (radiusPx < 1.0) { emit(1.0, nm, depth); return; }
  float rotation = ign(gl_FragCoord.xy) * 2.0 * ET_PI;
  float jitter = ign(gl_FragCoord.yx + 17.0);
  float occlusion = 0.0;
  for (int d = 0; d < ao.directions; ++d) {
    float a = rotation + 2.0 * ET_PI * float(d) / float(ao.directions);
    vec2 dir = vec2(cos(a), sin(a));
    float best = 0.0;
    for (int s = 0; s < ao.steps; ++s) {
      float t = (float(s) + jitter) / float(ao.steps);
      vec2 offset = dir * max(1.0, t * radiusPx);
      ivec2 q = px + ivec2(round(offset));
      if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) break;
      if (texelFetch(u_depth, q, 0).r >= 1.0) continue;
      vec3 h = viewPosition(q) - p;
      float dist = length(h);
      if (dist < 1e-6 || dist > ao.radius) continue;
      float sinH = dot(n, h) / dist;
      float falloff = 1.0 - (dist * dist) / (ao.radius * ao.radius);
      best = max(best, max(0.0, sinH - ao.bias) / (1.0 - ao.bias) * falloff);
    }
    occlusion += best;
  }
  occlusion /= float(ao.directions);
  emit(max(0.0, 1.0 - ao.intensity * occlusion), nm, depth);
}
