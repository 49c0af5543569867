// One triangle covering the viewport; vUv in [0,1]² over the visible part.
// ET_FULLSCREEN_FAR: at window depth 1 (NDC z = 1), so that a depth test against the scene's
// depth lets only the pixels nothing covers run the fragment shader (the background pass: early
// depth test, which a fragment shader writing gl_FragDepth would turn off).
out vec2 vUv;
void main() {
  vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
  vUv = p;
#ifdef ET_FULLSCREEN_FAR
  gl_Position = vec4(p * 2.0 - 1.0, 1.0, 1.0);
#else
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
#endif
}
