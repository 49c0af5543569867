// Cube-map and equirect directions. CPU twin of the equirect convention:
// render/core/environment.cpp (equirectDirection / equirectUv).

// Unit-face point (not normalised) of cube face `face` (GL order +X,-X,+Y,-Y,+Z,-Z) at
// face coordinates st in [0,1]^2 (s along the texture's x, t along its rows), following
// the OpenGL 4.5 spec, table 8.19, inverted.
vec3 cubeFacePoint(int face, vec2 st) {
  vec2 ab = st * 2.0 - 1.0;
  if (face == 0) return vec3(1.0, -ab.y, -ab.x);
  if (face == 1) return vec3(-1.0, -ab.y, ab.x);
  if (face == 2) return vec3(ab.x, 1.0, ab.y);
  if (face == 3) return vec3(ab.x, -1.0, -ab.y);
  if (face == 4) return vec3(ab.x, -ab.y, 1.0);
  return vec3(-ab.x, -ab.y, -1.0);
}

vec3 cubeFaceDirection(int face, vec2 st) { return normalize(cubeFacePoint(face, st)); }

// u = 0.5 + atan(x, -z) / 2pi, v = acos(y) / pi: image row 0 is +y, the centre is -z.
vec2 equirectUv(vec3 d) {
  return vec2(0.5 + atan(d.x, -d.z) / (2.0 * ET_PI), acos(clamp(d.y, -1.0, 1.0)) / ET_PI);
}
