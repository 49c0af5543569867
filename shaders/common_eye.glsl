// The eye's corneal ray trace in the eye-local frame (mm; origin at the
// eyeball centre, +z out of the front). GLSL twin of render/core/eye_model.cpp:
// the GL test RefractionGl.* checks it against the CPU trace.
// u_eyeGeometry = (apex z, limbus z, iris plane z, cap height), computed on the CPU.

uniform vec4 u_eyeGeometry;
// (limbus radius, cornea apex radius R, sclera radius, 0) in mm, per eye: a loaded eye's come
// from its fit (render/core/eye_fit.h); 0 where unset: the look's eye.* parameters.
uniform vec4 u_eyeShape;

float limbusRadius() { return u_eyeShape.x > 0.0 ? u_eyeShape.x : eye.limbus_radius; }
float corneaApexRadius() { return u_eyeShape.y > 0.0 ? u_eyeShape.y : eye.cornea_apex_radius; }

float corneaP() { return 1.0 - eye.cornea_eccentricity * eye.cornea_eccentricity; }

vec3 corneaNormalAt(vec3 q) {
  float za = u_eyeGeometry.x - q.z;
  return normalize(vec3(q.xy, corneaApexRadius() - corneaP() * za));
}

// First hit of o + t d with the corneal cap (Nishino & Nayar ellipsoid); false on a miss.
bool intersectCornea(vec3 o, vec3 d, out vec3 q, out vec3 n) {
  float p = corneaP(), R = corneaApexRadius(), A = u_eyeGeometry.x - o.z;
  float a = p * d.z * d.z + dot(d.xy, d.xy);
  float b = -2.0 * p * A * d.z + 2.0 * R * d.z + 2.0 * dot(o.xy, d.xy);
  float c = p * A * A - 2.0 * R * A + dot(o.xy, o.xy);
  float disc = b * b - 4.0 * a * c;
  q = vec3(0.0);
  n = vec3(0.0, 0.0, 1.0);
  if (disc < 0.0 || a <= 0.0) return false;
  float s = sqrt(disc);
  for (int i = 0; i < 2; ++i) {
    float t = (i == 0 ? (-b - s) : (-b + s)) / (2.0 * a);
    if (t <= 0.0) continue;
    vec3 h = o + t * d;
    float za = u_eyeGeometry.x - h.z;
    if (za < 0.0 || za > u_eyeGeometry.w) continue;
    q = h;
    n = corneaNormalAt(h);
    return true;
  }
  return false;
}

// Refracted ray from cornea point q (normal n) for view direction d, to the iris plane.
bool traceToIrisPlane(vec3 q, vec3 n, vec3 d, out vec3 irisPoint) {
  vec3 t = refract(d, n, 1.0 / cornea.ior);
  irisPoint = q;
  if (dot(t, t) == 0.0 || t.z >= 0.0) return false;
  irisPoint = q + t * ((u_eyeGeometry.z - q.z) / t.z);
  return true;
}

// Concave normal for the iris caustics (spec 1.5): the corneal normal above
// iris point xy, inverted in x and y, z scaled by iris.caustic_z_scale.
vec3 concaveIrisNormal(vec2 xy) {
  float rho = min(length(xy), limbusRadius());
  float R = corneaApexRadius(), p = corneaP();
  float za = (R - sqrt(max(0.0, R * R - p * rho * rho))) / p;
  vec3 nc = normalize(vec3(xy, R - p * za));
  return normalize(vec3(-nc.xy, nc.z * iris.caustic_z_scale));
}

// The iris darkening curve (a curve parameter sampled to ET_CURVE_SAMPLES floats).
float irisDarkening(float t) {
  float x = clamp(t, 0.0, 1.0) * float(ET_CURVE_SAMPLES - 1);
  int i = min(int(floor(x)), ET_CURVE_SAMPLES - 2);
  return mix(iris.darkening[i], iris.darkening[i + 1], x - float(i));
}

// Azimuthal-equidistant texture coordinate of eye-local direction dir (sclera texture).
vec2 scleraUv(vec3 dir) {
  float theta = acos(clamp(dir.z, -1.0, 1.0));
  float r = theta / ET_PI;
  vec2 a = length(dir.xy) > 1e-6 ? normalize(dir.xy) : vec2(1.0, 0.0);
  return 0.5 + 0.5 * r * a;
}
