// Eyelash strands on lash cards (docs/SMALL_PARTS.md), shared by eyelashes.frag and the shadow
// pass: procedural strand coverage in the cards' strand coordinates (the ET_ATTR_PART_DATA
// attribute, render/core/part_geometry.h lashStrandCoordinates: x mm along the lid from the
// card's end, y root 0 .. tip 1, z x / card length, w card index) and hashed alpha testing
// (Wyman & McGuire 2017, "Hashed Alpha Testing"), which keeps a strand thinner than a pixel as
// a stable, stochastic fraction of its pixels instead of a sheet or nothing.
// Needs the look group `eyelashes` (generated uniforms) and fragment derivatives.

// PCG3D (Jarzynski & Olano 2020, "Hash Functions for GPU Rendering").
uvec3 lashPcg3(uvec3 v) {
  v = v * 1664525u + 1013904223u;
  v.x += v.y * v.z; v.y += v.z * v.x; v.z += v.x * v.y;
  v ^= v >> 16u;
  v.x += v.y * v.z; v.y += v.z * v.x; v.z += v.x * v.y;
  return v;
}

vec3 lashHash3(vec3 p) { return vec3(lashPcg3(uvec3(ivec3(floor(p)) + 65536))) * (1.0 / 4294967296.0); }

// A strand's random numbers: strand i of card c.
vec4 lashStrandRandom(float i, float card) {
  uvec3 h = lashPcg3(uvec3(uint(int(i) + 1048576), uint(int(card) + 4096), 7u));
  uvec3 g = lashPcg3(h.zxy ^ 0x9e3779b9u);
  return vec4(vec2(h.xy), vec2(g.xy)) * (1.0 / 4294967296.0);
}

struct LashSample {
  float coverage;  // of the pixel by strands, 0..1 (box filter across the strand, over the pixel footprint)
  float across;    // -1..1 across the strand that covers most, 0 at its axis
  float slope;     // that strand's lateral lean d(x)/d(y): mm along the lid per card height
  float root;      // 0 at its root .. 1 at its tip
};

// Strands are spaced 1/density mm along the lid, with jittered roots, lengths of 60-100% of the
// card (shorter towards the card's ends, like the corners of the eye), a lean and a curl of up
// to eyelashes.spread mm, and a width of eyelashes.thickness mm tapering towards the tip; a
// lower lid's cards (c.w < 0) carry eyelashes.lower_density of that, thinner and shorter.
// footprint: the pixel's size in mm along the lid (and in card heights along the strand).
LashSample lashCoverage(vec4 c, vec2 footprint) {
  LashSample r = LashSample(0.0, 0.0, 0.0, 0.0);
  bool lower = c.w < 0.0;
  float density = max(eyelashes.density * (lower ? eyelashes.lower_density : 1.0), 1e-3);
  float spread = eyelashes.spread, thickness = eyelashes.thickness * (lower ? 0.8 : 1.0);
  float fw = max(footprint.x, 1e-4), ft = max(footprint.y, 1e-4);
  float ends = smoothstep(0.0, 0.18, c.z) * smoothstep(1.0, 0.82, c.z);
  float first = floor((c.x - 1.5 * spread) * density) - 1.0;
  float transmit = 1.0, best = 0.0;
  for (int k = 0; k < 12; ++k) {
    float i = first + float(k);
    if (i > (c.x + 1.5 * spread) * density + 1.0) break;
    vec4 h = lashStrandRandom(i, c.w);
    float len = mix(0.6, 1.0, h.y) * mix(0.45, 1.0, ends) * (lower ? 0.75 : 1.0);
    float t = c.y / len;  // 0 root .. 1 tip of this strand
    if (t > 1.0 + ft / len) continue;
    float lean = (2.0 * h.z - 1.0) * spread, curl = (2.0 * h.w - 1.0) * 0.5 * spread;
    float centre = (i + 0.15 + 0.7 * h.x) / density + lean * t + curl * t * t;
    float hw = 0.5 * thickness * (1.0 - 0.8 * pow(clamp(t, 0.0, 1.0), 1.5));
    float d = abs(c.x - centre);
    float cov = clamp((min(d + 0.5 * fw, hw) - max(d - 0.5 * fw, -hw)) / fw, 0.0, 1.0);
    cov *= clamp((1.0 - t) * len / ft + 0.5, 0.0, 1.0);  // the tip, filtered along the strand
    transmit *= 1.0 - cov;
    if (cov > best) {
      best = cov;
      // A strand thinner than the pixel is seen whole: its normals average to the card's.
      r.across = clamp((c.x - centre) / max(hw, 1e-5), -1.0, 1.0) * clamp(2.0 * hw / fw, 0.0, 1.0);
      r.slope = (lean + 2.0 * curl * t) / len;
      r.root = clamp(t, 0.0, 1.0);
    }
  }
  r.coverage = 1.0 - transmit;
  return r;
}

// The hashed alpha threshold at object-space point p (Wyman & McGuire 2017, isotropic form):
// a hash on a grid of about one pixel, blended between the two nearest power-of-two scales
// so the pattern neither swims nor pops as the distance changes, then remapped to a uniform
// distribution. Keep a fragment when its coverage >= the threshold.
float lashHashedThreshold(vec3 p) {
  float maxDeriv = max(length(dFdx(p)), length(dFdy(p)));
  float pixScale = 1.0 / max(maxDeriv, 1e-8);
  float lg = log2(pixScale);
  vec2 scales = vec2(exp2(floor(lg)), exp2(ceil(lg)));
  vec2 a = vec2(lashHash3(floor(scales.x * p)).x, lashHash3(floor(scales.y * p)).x);
  float f = fract(lg);
  float x = mix(a.x, a.y, f);
  float m = min(f, 1.0 - f);
  vec3 cases = vec3(x * x / (2.0 * m * (1.0 - m)), (x - 0.5 * m) / (1.0 - m), 1.0 - (1.0 - x) * (1.0 - x) / (2.0 * m * (1.0 - m)));
  float t = x < 1.0 - m ? (x < m ? cases.x : cases.y) : cases.z;
  return clamp(t, 1e-6, 1.0);
}

// The pixel footprint of strand coordinates c: mm along the lid, card heights along the strand.
vec2 lashFootprint(vec4 c) {
  return vec2(length(vec2(dFdx(c.x), dFdy(c.x))), length(vec2(dFdx(c.y), dFdy(c.y))));
}

// The one alpha test of lashes, for the surface pass and the shadow pass alike: true when the
// fragment at object-space p with strand coordinates c is kept. opacity scales the coverage
// (1 in the surface pass; the shadow pass may pass less for fainter lash shadows).
bool lashKeep(vec4 c, vec3 p, float opacity) {
  return lashCoverage(c, lashFootprint(c)).coverage * opacity >= lashHashedThreshold(p);
}
