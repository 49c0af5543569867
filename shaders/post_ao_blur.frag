// Edge-aware 5x5 blur of the raw AO: neighbours count by depth (relative view
// depth difference) and normal similarity, and only within the same material.
in vec2 vUv;
layout(binding = ET_TEX_SOURCE) uniform sampler2D u_source;
layout(binding = ET_TEX_DEPTH) uniform sampler2D u_depth;
layout(binding = ET_TEX_NORMAL_MATERIAL) uniform sampler2D u_normalMaterial;
uniform mat4 u_invProjection;
layout(location = 0) out vec4 outAo;

float viewDepth(ivec2 px) {
  float d = texelFetch(u_depth, px, 0).r;
  vec4 v = u_invProjection * vec4(0.0, 0.0, d * 2.0 - 1.0, 1.0);
  return -v.z / v.w;
}

void main() {
  ivec2 px = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(u_source, 0);
  float centre = texelFetch(u_source, px, 0).r;
  if (!ao.blur) { outAo = vec4(centre); return; }
  vec4 nm = texelFetch(u_normalMaterial, px, 0);
  float z = viewDepth(px);
  float sum = 0.0, weight = 0.0;
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) {
      ivec2 q = clamp(px + ivec2(dx, dy), ivec2(0), size - 1);
      vec4 qnm = texelFetch(u_normalMaterial, q, 0);
      if (abs(qnm.w - nm.w) > 0.5) continue;
      float dz = abs(viewDepth(q) - z) / max(z, 1e-6);
      float w = exp(-dz * 200.0) * max(0.0, dot(qnm.xyz, nm.xyz)) * exp(-0.2 * float(dx * dx + dy * dy));
      sum += texelFetch(u_source, q, 0).r * w;
      weight += w;
    }
  outAo = vec4(weight > 0.0 ? sum / weight : centre);
}
