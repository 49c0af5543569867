// A/B comparison of two display-encoded images for the editor viewport:
// u_mode 0 shows A left of u_split (a fraction of the width) and B right of it;
// u_mode 1 shows |A - B| * u_gain, per channel, in display values.
// B may be smaller than A (the editor's path-traced reference): it is then stretched over A with
// its linear filter; at the same size its texels are taken exactly.
in vec2 vUv;
uniform sampler2D u_a;
uniform sampler2D u_b;
uniform int u_mode;
uniform float u_split;
uniform float u_gain;
layout(location = 0) out vec4 outColor;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec3 a = texelFetch(u_a, p, 0).rgb;
  ivec2 sizeA = textureSize(u_a, 0);
  vec3 b = textureSize(u_b, 0) == sizeA ? texelFetch(u_b, p, 0).rgb : texture(u_b, gl_FragCoord.xy / vec2(sizeA)).rgb;
  if (u_mode == 1) {
    outColor = vec4(clamp(abs(a - b) * u_gain, 0.0, 1.0), 1.0);
  } else {
    outColor = vec4(gl_FragCoord.x < u_split * float(textureSize(u_a, 0).x) ? a : b, 1.0);
  }
}
