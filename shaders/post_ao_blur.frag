// Edge-aware blur of the raw AO, and at ao.resolution = half its upsample to full size
// (a joint bilateral upsample, Kopf et al. 2007): each output pixel averages the AO
// texels around it, weighted by the relative view-depth difference and the normal
// similarity between the pixel and the full-size pixel each texel was computed for
// (post_ao.frag), only within the same material, with a Gaussian in screen distance.
// Full size: the 5x5 neighbourhood. Half size: the 3x3 texels around the pixel's own (a
// 6x6 pixel footprint). Without ao.blur the best-matching texel is taken, unblended.
// Pixels of materials that receive no AO (receivesAo) are 1, unfiltered.
// Each texel carries its guide (post_ao.frag): AO, view depth, normalMaterial, in one fetch.
in vec2 vUv;
layout(binding = ET_TEX_SOURCE) uniform usampler2D u_source;
layout(binding = ET_TEX_DEPTH) uniform sampler2D u_depth;
layout(binding = ET_TEX_NORMAL_MATERIAL) uniform sampler2D u_normalMaterial;
uniform mat4 u_invProjection;
uniform int u_aoScale;  // full-size pixels per AO texel along each axis (1 or 2)
layout(location = 0) out vec4 outAo;

float viewDepth(ivec2 px) {
  float d = texelFetch(u_depth, px, 0).r;
  vec4 v = u_invProjection * vec4(0.0, 0.0, d * 2.0 - 1.0, 1.0);
  return -v.z / v.w;
}

void main() {
  ivec2 px = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(u_depth, 0);
  ivec2 aoSize = textureSize(u_source, 0);
  ivec2 own = min(px / u_aoScale, aoSize - 1);
  if (u_aoScale == 1 && !ao.blur) { outAo = vec4(uintBitsToFloat(texelFetch(u_source, own, 0).r)); return; }
  vec4 nm = texelFetch(u_normalMaterial, px, 0);
  if (!receivesAo(int(nm.w + 0.5))) { outAo = vec4(1.0); return; }
  float z = viewDepth(px);
  int reach = u_aoScale == 1 ? 2 : 1;
  float sum = 0.0, weight = 0.0, bestWeight = 0.0, best = 1.0;
  for (int dy = -reach; dy <= reach; ++dy)
    for (int dx = -reach; dx <= reach; ++dx) {
      ivec2 q = clamp(own + ivec2(dx, dy), ivec2(0), aoSize - 1);
      ivec2 qpx = min(q * u_aoScale, size - 1);  // the full-size pixel texel q was computed for
      uvec4 g = texelFetch(u_source, q, 0);
      vec4 qnm = vec4(unpackHalf2x16(g.b), unpackHalf2x16(g.a));
      if (abs(qnm.w - nm.w) > 0.5) continue;
      vec2 d = vec2(qpx - px);
      float dz = abs(uintBitsToFloat(g.g) - z) / max(z, 1e-6);
      float w = exp(-dz * 200.0) * max(0.0, dot(qnm.xyz, nm.xyz)) * exp(-0.2 * dot(d, d));
      float a = uintBitsToFloat(g.r);
      sum += a * w;
      weight += w;
      if (w > bestWeight) { bestWeight = w; best = a; }
    }
  // No texel of this pixel's material nearby (a feature thinner than one AO texel): unoccluded.
  float centre = u_aoScale == 1 ? uintBitsToFloat(texelFetch(u_source, own, 0).r) : 1.0;
  if (!ao.blur) { outAo = vec4(bestWeight > 0.0 ? best : centre); return; }
  outAo = vec4(weight > 0.0 ? sum / weight : centre);
}
