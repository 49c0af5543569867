// The spec's shading formulas (Chiang & Fyffe 2010). CPU twin: render/core/shading.h.

// Soft shadow terminator (spec 1.2.1): exp(-θ²/2 - θ⁶/10), θ = acos(n·l) ∈ [0, π].
float softTerminator(float nDotL) {
  float theta = acos(clamp(nDotL, -1.0, 1.0));
  float t2 = theta * theta;
  return exp(-0.5 * t2 - 0.1 * t2 * t2 * t2);
}

float lambert(float nDotL) { return max(0.0, nDotL); }

// (k+2)(k+4) / (8π (2^(-k/2) + k)) (spec 1.3.1).
float blinnPhongNormalization(float k) {
  return (k + 2.0) * (k + 4.0) / (8.0 * ET_PI * (exp2(-k / 2.0) + k));
}

// ((i-1)² + 4i(1 - max(0, n·v))⁵) / (i+1)² (spec 1.3.1).
float fresnelSpec(float ior, float nDotV) {
  float c = 1.0 - max(0.0, nDotV);
  float c5 = c * c * c * c * c;
  return ((ior - 1.0) * (ior - 1.0) + 4.0 * ior * c5) / ((ior + 1.0) * (ior + 1.0));
}

// S / α_s; zero below the geometric horizon (the spec's S has no cosine; shading.light_specular
// = physical adds pi (n.l)).
float specularLobe(vec3 ns, vec3 ng, vec3 l, vec3 v, float k, float ior) {
  if (dot(ng, l) <= 0.0) return 0.0;
  vec3 h = normalize(l + v);
  // pow(0, k) is undefined in GLSL for some inputs: clamp the base away from 0.
  float nh = max(dot(ns, h), 0.0);
  float s = blinnPhongNormalization(k) * (nh > 0.0 ? pow(nh, k) : 0.0) * fresnelSpec(ior, dot(ns, v));
  // shading.light_specular = physical: the lobe as a BRDF under a light of irradiance pi E
  // (the units of the diffuse term), i.e. times pi (n.l).
  if (shading.light_specular == SHADING_LIGHT_SPECULAR_PHYSICAL) s *= ET_PI * max(dot(ns, l), 0.0);
  return s;
}
