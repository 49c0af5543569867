// Eye occlusion shell (a thin mesh over the eye opening whose open edge runs along the lid
// margins, e.g. ICT M_EyeOcclusion, Character Creator Std_Eye_Occlusion): multiplies the
// radiance of the eyeball below it (a stencil keeps it off the skin; docs/SMALL_PARTS.md).
// The mask is the distance from this point of the shell to the shell's open rim
// (render/core/part_geometry.h occlusionRim, measured per pixel against the rim's segments),
// divided by the depth of the opening: 1 at the lids and in the narrow corners, easing to 0
// at eye_occlusion.softness of the way in, and lighter along the lower lid
// (eye_occlusion.lower_lid). CPU twin: occlusionMask().
in vec3 vWorldPos;
in vec3 vNormal;
in vec2 vUv;
in vec4 vTangent;

uniform mat4 u_modelInverse;
uniform vec4 u_rimPoints[ET_RIM_MAX_POINTS];   // object space, w = loop; closed loops
uniform int u_rimPointCount;                   // 0: no rim (a shell without an open edge)
uniform vec4 u_rimLoops[ET_RIM_MAX_LOOPS];     // xyz centroid, w the opening's depth (mm)
uniform vec4 u_rimLoopExtent[ET_RIM_MAX_LOOPS];  // half extents of each loop
layout(location = 0) out vec4 outLinear;

// Distance from p to the nearest rim segment; loop: its loop (-1 without a rim).
float rimDistance(vec3 p, out int loop) {
  float best = 1e30;
  loop = -1;
  for (int i = 0; i + 1 < u_rimPointCount; ++i) {
    vec4 a = u_rimPoints[i], b = u_rimPoints[i + 1];
    if (a.w != b.w) continue;
    vec3 ab = b.xyz - a.xyz;
    float t = clamp(dot(p - a.xyz, ab) / max(dot(ab, ab), 1e-12), 0.0, 1.0);
    float d = length(p - a.xyz - t * ab);
    if (d < best) { best = d; loop = int(a.w); }
  }
  return loop < 0 ? 0.0 : best;
}

float occlusionMask(vec3 p) {
  int loop;
  float d = rimDistance(p, loop);
  if (loop < 0) return 0.0;
  vec4 l = u_rimLoops[loop];
  float x = clamp(d / (max(eye_occlusion.softness, 1e-3) * l.w), 0.0, 1.0);
  float fall = 1.0 - x * x * (3.0 - 2.0 * x);
  float up = clamp((p.y - l.y) / max(u_rimLoopExtent[loop].y, 1e-3), -1.0, 1.0);
  return fall * mix(eye_occlusion.lower_lid, 1.0, smoothstep(-0.6, 0.6, up));
}

void main() {
  vec3 p = (u_modelInverse * vec4(vWorldPos, 1.0)).xyz;
  float mask = occlusionMask(p);
  outLinear = vec4(vec3(1.0 - eye_occlusion.strength * mask), 1.0);
}
