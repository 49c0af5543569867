// Shadow casters: linear view depth, 0..1 over the map's near..far (scene units), so
// orthographic and perspective maps compare and filter alike (common_shadow.glsl).
in float vViewDepth;

uniform vec2 u_depthRange;  // near, far

void main() {
  gl_FragDepth = clamp((vViewDepth - u_depthRange.x) / (u_depthRange.y - u_depthRange.x), 0.0, 1.0);
}
