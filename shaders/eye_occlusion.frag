// Eye occlusion shell (a thin mesh over the eye and lid margins, e.g. ICT M_EyeOcclusion,
// Character Creator Std_Eye_Occlusion): multiplies the radiance below it. The mask rises
// from the shell's open centre to its rim in UV (the shells are unwrapped as a ring
// around the eye opening), so the eye darkens softly towards the lids and corners.
in vec3 vWorldPos;
in vec3 vNormal;
in vec2 vUv;
in vec4 vTangent;

uniform vec4 u_uvRect;  // the part's UV bounds: min u, min v, max u, max v
layout(location = 0) out vec4 outLinear;

void main() {
  vec2 c = 0.5 * (u_uvRect.xy + u_uvRect.zw), halfSize = max(0.5 * (u_uvRect.zw - u_uvRect.xy), vec2(1e-6));
  vec2 q = (vUv - c) / halfSize;                  // -1..1 across the shell
  float r = max(abs(q.x), abs(q.y));          // 0 centre, 1 rim
  float mask = smoothstep(1.0 - eye_occlusion.softness, 1.0, r);
  outLinear = vec4(vec3(1.0 - eye_occlusion.strength * mask), 1.0);
}
