// One face of one environment prefilter level (render/gl/environment_gpu.cpp): the source
// cube convolved with the normalised lobe ((n+1)/2pi) max(0, r.w)^n around the texel's
// direction r. n = 1 is the cosine kernel of E_d (irradiance / pi, spec 1.2.1); n = k/4
// the specular level of Blinn-Phong exponent k (spec 1.3.1; docs/ENVIRONMENT.md).
//
// ET_PREFILTER_BRUTE_FORCE: every texel of source mip u_sourceLod (texelFetch from a 2D-array
// view of the cube), weighted by lobe x texel
// solid angle and divided by the sum of the weights (exact for a uniform map). For wide lobes.
// Otherwise: a grid quadrature around r from the source mips (below). For narrow lobes.
#include "common_cubemap.glsl"

layout(binding = ET_TEX_ENV_SOURCE) uniform samplerCube u_source;
layout(binding = ET_TEX_SOURCE) uniform sampler2DArray u_sourceFaces;  // the same cube, faces as layers
uniform int u_face;
uniform float u_size;         // output face size, texels
uniform float u_exponent;     // lobe exponent n
uniform float u_sourceSize;   // brute force: face size of mip u_sourceLod; else of mip 0
uniform float u_sourceLod;

layout(location = 0) out vec4 outColor;

void main() {
  vec3 r = cubeFaceDirection(u_face, gl_FragCoord.xy / u_size);
  float n = u_exponent;
  vec3 sum = vec3(0.0);
#ifdef ET_PREFILTER_BRUTE_FORCE
  float wsum = 0.0;
  int S = int(u_sourceSize);
  for (int f = 0; f < 6; ++f)
    for (int y = 0; y < S; ++y)
      for (int x = 0; x < S; ++x) {
        vec3 p = cubeFacePoint(f, (vec2(x, y) + 0.5) / u_sourceSize);
        float iq = inversesqrt(dot(p, p));
        vec3 d = p * iq;
        float c = dot(r, d);
        if (c <= 0.0) continue;
        // texel solid angle ~ (2/S)^2 / |p|^3 (the constant cancels in sum / wsum)
        float w = pow(c, n) * iq * iq * iq;
        sum += w * texelFetch(u_sourceFaces, ivec3(x, y, f), int(u_sourceLod)).rgb;
        wsum += w;
      }
  sum /= max(wsum, 1e-30);
#else
  // Grid quadrature in the tangent plane of r: points r + x tx + y ty on a square grid of
  // spacing h = 0.6 sigma (sigma = 1/sqrt(n) rad, the lobe's width) out to 3.3 sigma, each
  // weighted by lobe x cell solid angle (cos^3 of the gnomonic projection) and read with
  // trilinear filtering from the source mip whose texel is h. That read blurs by about a
  // box plus a tent of width h (variance h^2/4), so the quadrature uses the slightly
  // sharper exponent n' with 1/n' = 1/n - h^2/4: the prefiltered lobe keeps the variance 1/n.
  vec3 up = abs(r.y) < 0.999 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
  vec3 tx = normalize(cross(up, r)), ty = cross(r, tx);
  float sigma = inversesqrt(max(n, 1.0));
  float h = 0.6 * sigma;
  float lod = max(log2(h / (0.5 * ET_PI / u_sourceSize)), 0.0);
  float nq = 1.0 / max(1.0 / n - 0.25 * h * h, 1e-6);
  int M = int(ceil(3.3 * sigma / h));
  float wsum = 0.0;
  for (int j = -M; j <= M; ++j)
    for (int i = -M; i <= M; ++i) {
      vec2 xy = vec2(float(i), float(j)) * h;
      float q = 1.0 + dot(xy, xy);
      if (q > 1.0 + 10.89 * sigma * sigma) continue;  // outside the 3.3-sigma disc
      float c = inversesqrt(q);  // cos of the angle from r
      float w = pow(c, nq) * c * c * c;
      sum += w * textureLod(u_source, r + xy.x * tx + xy.y * ty, lod).rgb;
      wsum += w;
    }
  sum /= wsum;
#endif
  outColor = vec4(sum, 1.0);
}
