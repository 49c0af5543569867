// The path-traced reference (render/offline/path_tracer.h): analytic checks on small synthetic
// scenes. White furnaces (a Lambertian sphere, and a scattering one, in a uniform environment
// show their albedo), refraction through a glass slab (the edge of a pattern moves by Snell's
// law), the corneal caustic against paraxial optics, the Fresnel equations, environment
// importance sampling, determinism. The spec-BRDF mode against the raster renderer is in
// tests/gl/test_path_tracer.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include "render/core/camera.h"
#include "render/core/environment.h"
#include "render/core/lash_strands.h"
#include "render/core/mesh_data.h"
#include "render/core/mesh_import.h"
#include "render/core/params.h"
#include "render/core/scene_parts.h"
#include "render/offline/environment_light.h"
#include "render/offline/path_optics.h"
#include "render/offline/path_tracer.h"

namespace eyetooth {
namespace {

constexpr double kPi = 3.14159265358979323846;

EnvironmentMap uniformEnvironment(float radiance, int w = 32) {
  EnvironmentMap m;
  m.equirect = Image(w, w / 2, 4);
  for (size_t i = 0; i < m.equirect.pixels.size(); i += 4) {
    m.equirect.pixels[i] = m.equirect.pixels[i + 1] = m.equirect.pixels[i + 2] = radiance;
    m.equirect.pixels[i + 3] = 1.0f;
  }
  m.source = "<uniform>";
  return m;
}

// A look with no lights, the environment on, the camera at `camera` looking at the origin.
Look furnaceLook(const glm::vec3& camera, float fov = 30.0f) {
  Look look;
  for (const LightParams& L : kLightParams) look.setI(L.enabled, 0);
  look.setI(P::env_enabled, 1);
  look.setF(P::env_intensity, 0.0f);
  look.setF(P::post_exposure, 0.0f);
  look.setV3(P::camera_position, camera);
  look.setV3(P::camera_target, glm::vec3(0.0f));
  look.setF(P::camera_fov, fov);
  return look;
}

SceneParts onePart(MeshData mesh, ShadingModel model) {
  SceneParts s;
  ScenePart p;
  p.name = "P";
  p.model = model;
  p.mesh = std::make_shared<MeshData>(std::move(mesh));
  s.parts.push_back(p);
  s.extentMin = glm::vec3(-1.0f);
  s.extentMax = glm::vec3(1.0f);
  for (const glm::vec3& q : s.parts[0].mesh->positions) {
    s.extentMin = glm::min(s.extentMin, q);
    s.extentMax = glm::max(s.extentMax, q);
  }
  s.boundsMin = s.extentMin;
  s.boundsMax = s.extentMax;
  return s;
}

// Mean of channel 0..2 over pixels whose coverage is 1 (fully on the object), and their count.
double meanCovered(const Image& img, int& count) {
  double sum = 0.0;
  count = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const float* p = img.at(x, y);
      if (p[3] < 1.0f) continue;
      sum += (p[0] + p[1] + p[2]) / 3.0;
      ++count;
    }
  return count ? sum / count : 0.0;
}

TEST(PathTracerFurnace, LambertSphereInUniformLightShowsItsAlbedo) {
  // A convex Lambertian sphere of albedo 0.8 under a uniform environment of radiance 1 reflects
  // 0.8 everywhere (nothing occludes it from itself): the estimator's mean, not its noise.
  Look look = furnaceLook({0, 0, 4});
  look.setV3(P::surface_diffuse_albedo, glm::vec3(0.8f));
  look.setF(P::surface_specular_albedo, 0.0f);
  const SceneParts s = onePart(makeUvSphere(1.0f, 96, 48), ShadingModel::Generic);
  const EnvironmentMap env = uniformEnvironment(1.0f);
  for (auto brdf : {PathSettings::Brdf::Physical, PathSettings::Brdf::Spec}) {
    PathSettings ps;
    ps.brdf = brdf;
    PathTracer t(s, look, 48, 48, ps, &env);
    ASSERT_TRUE(t.addSamples(32));
    const Image img = t.beauty();
    int n = 0;
    const double mean = meanCovered(img, n);
    EXPECT_GT(n, 400);
    EXPECT_NEAR(mean, 0.8, 0.008) << (brdf == PathSettings::Brdf::Spec ? "spec" : "physical");
    // The background shows the environment, alpha 0.
    EXPECT_NEAR(img.at(0, 0)[0], 1.0f, 1e-5f);
    EXPECT_EQ(img.at(0, 0)[3], 0.0f);
  }
}

TEST(PathTracerFurnace, ScatteringSphereConservesEnergy) {
  // Skin's subsurface transport (a normalized Christensen-Burley profile) moves light, it
  // neither makes nor loses it: a large skin sphere of constant albedo 0.5, no specular, in a
  // uniform environment shows 0.5.
  Look look = furnaceLook({0, 0, 200});
  look.setI(P::skin_albedo_mode, 1);  // constant
  look.setV3(P::skin_diffuse_albedo, glm::vec3(0.5f));
  look.setF(P::skin_region_strength, 0.0f);
  look.setF(P::skin_specular_albedo, 0.0f);
  const SceneParts s = onePart(makeUvSphere(50.0f, 96, 48), ShadingModel::Skin);
  const EnvironmentMap env = uniformEnvironment(1.0f);
  PathTracer t(s, look, 40, 40, PathSettings{}, &env);
  ASSERT_TRUE(t.addSamples(32));
  int n = 0;
  const double mean = meanCovered(t.beauty(), n);
  EXPECT_GT(n, 300);
  EXPECT_NEAR(mean, 0.5, 0.01);
}

// A box [lo, hi] with outward flat normals (24 vertices).
MeshData box(const glm::vec3& lo, const glm::vec3& hi) {
  MeshData m;
  auto quad = [&](glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
    const uint32_t base = uint32_t(m.positions.size());
    m.positions.insert(m.positions.end(), {a, b, c, d});
    const glm::vec3 n = glm::normalize(glm::cross(b - a, d - a));
    for (int i = 0; i < 4; ++i) m.normals.push_back(n);
    m.uvs.insert(m.uvs.end(), {{0, 0}, {1, 0}, {1, 1}, {0, 1}});
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  };
  const glm::vec3 p000 = lo, p111 = hi;
  const glm::vec3 p100(hi.x, lo.y, lo.z), p010(lo.x, hi.y, lo.z), p001(lo.x, lo.y, hi.z);
  const glm::vec3 p110(hi.x, hi.y, lo.z), p101(hi.x, lo.y, hi.z), p011(lo.x, hi.y, hi.z);
  quad(p001, p101, p111, p011);  // +z
  quad(p100, p000, p010, p110);  // -z
  quad(p101, p100, p110, p111);  // +x
  quad(p000, p001, p011, p010);  // -x
  quad(p011, p111, p110, p010);  // +y
  quad(p000, p100, p101, p001);  // -y
  computeTangents(m);
  return m;
}

// The plane z = 0, x and y in [-s, s], facing +z, uv = (x, y) / 2s + 0.5.
MeshData plane(float s) {
  MeshData m;
  m.positions = {{-s, -s, 0}, {s, -s, 0}, {s, s, 0}, {-s, s, 0}};
  m.normals.assign(4, glm::vec3(0, 0, 1));
  m.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  m.indices = {0, 1, 2, 0, 2, 3};
  computeTangents(m);
  return m;
}

// Sub-pixel column where the middle rows cross halfway between the dark and the bright side.
double edgeColumn(const Image& img) {
  double sum = 0.0;
  int rows = 0;
  for (int y = img.height / 2 - 4; y < img.height / 2 + 4; ++y) {
    auto v = [&](int x) { return double(img.at(x, y)[0]); };
    double dark = 0.0, bright = 0.0;
    for (int x = 0; x < 8; ++x) dark += v(x) / 8.0;
    for (int x = img.width - 8; x < img.width; ++x) bright += v(x) / 8.0;
    const double half = 0.5 * (dark + bright);
    for (int x = 0; x + 1 < img.width; ++x)
      if (v(x) < half && v(x + 1) >= half) {
        sum += x + 0.5 + (half - v(x)) / (v(x + 1) - v(x));
        ++rows;
        break;
      }
  }
  return rows ? sum / rows : -1.0;
}

TEST(PathTracerRefraction, GlassSlabShiftsAnEdgeBySnellsLaw) {
  // A black|white edge at x = 0 on the plane z = 0, seen from 30 degrees off its normal through
  // a 10 mm slab of n = 1.5 lying on it at 5..15 mm. Along a ray at angle theta, the slab moves
  // the point the ray meets on the plane by t (tan theta - tan theta_t), sin theta_t = sin theta / n,
  // so the edge appears where the unobstructed ray meets x = -t (tan theta - tan theta_t).
  const double theta = 30.0 * kPi / 180.0, dist = 100.0, n = 1.5, t = 10.0;
  Look look = furnaceLook(glm::vec3(float(dist * std::sin(theta)), 0.0f, float(dist * std::cos(theta))), 8.0f);
  look.setV3(P::surface_diffuse_albedo, glm::vec3(1.0f));
  look.setF(P::surface_specular_albedo, 0.0f);
  look.setF(P::cornea_ior, float(n));
  SceneParts s = onePart(plane(40.0f), ShadingModel::Generic);
  auto pattern = std::make_shared<Image>(256, 1, 4);
  for (int x = 0; x < 256; ++x)
    for (int c = 0; c < 4; ++c) pattern->at(x, 0)[c] = x < 128 && c < 3 ? 0.0f : 1.0f;
  s.parts[0].textures["albedo"].image = pattern;
  const SceneParts bare = s;
  ScenePart slab;
  slab.name = "slab";
  slab.model = ShadingModel::Cornea;  // a clear part outside any eye: a dielectric mesh
  slab.mesh = std::make_shared<MeshData>(box({-40, -40, 5}, {40, 40, 15}));
  s.parts.push_back(slab);
  const EnvironmentMap env = uniformEnvironment(1.0f);
  const int W = 160, H = 48;
  PathTracer withSlab(s, look, W, H, PathSettings{}, &env), without(bare, look, W, H, PathSettings{}, &env);
  ASSERT_TRUE(withSlab.addSamples(24));
  ASSERT_TRUE(without.addSamples(8));
  const double c0 = edgeColumn(without.beauty()), c1 = edgeColumn(withSlab.beauty());
  ASSERT_GT(c0, 0.0);
  ASSERT_GT(c1, 0.0);
  // Where the unobstructed ray through column c meets the plane (y = 0: the middle row).
  const Camera cam = Camera::fromLook(look);
  auto planeX = [&](double col, double& angle) {
    glm::dvec3 o, d;
    cam.primaryRay(col, H / 2.0, W, H, o, d);
    angle = std::acos(-d.z);
    return o.x - o.z / d.z * d.x;
  };
  double a0, a1;
  EXPECT_NEAR(planeX(c0, a0), 0.0, 0.1);  // the bare edge is where it is drawn (0.1 mm ~ 1 px)
  const double x1 = planeX(c1, a1);
  const double expected = -t * (std::tan(a1) - std::tan(std::asin(std::sin(a1) / n)));
  EXPECT_NEAR(x1, expected, 0.1) << "edge at column " << c1 << " (bare " << c0 << ")";
  EXPECT_LT(expected, -2.0);  // the shift is many pixels: the test measures something
}

TEST(PathOptics, DielectricFresnel) {
  EXPECT_NEAR(dielectricFresnel(1.0, 1.0 / 1.5), 0.04, 1e-9);
  EXPECT_NEAR(dielectricFresnel(1.0, 1.5), 0.04, 1e-9);  // the same from inside
  EXPECT_NEAR(dielectricFresnel(0.0, 1.0 / 1.5), 1.0, 1e-9);  // grazing
  EXPECT_EQ(dielectricFresnel(0.3, 1.5), 1.0);  // beyond the critical angle (cos 0.745)
  // Brewster's angle: r_p = 0, so R = r_s^2 / 2 (tan theta_B = n).
  const double thetaB = std::atan(1.5), cosT = std::cos(std::asin(std::sin(thetaB) / 1.5));
  const double rs = (std::cos(thetaB) - 1.5 * cosT) / (std::cos(thetaB) + 1.5 * cosT);
  EXPECT_NEAR(dielectricFresnel(std::cos(thetaB), 1.0 / 1.5), 0.5 * rs * rs, 1e-9);
}

TEST(PathOptics, CorneaCausticWithoutRefractionIsProjection) {
  // With ior 1 the cornea bends nothing: the path is the straight line, and the irradiance on the
  // iris plane is the perpendicular irradiance times cos of the light's angle to the plane.
  const EyeGeometry g;
  const glm::dvec3 x(1.0, -0.5, g.irisZ());
  const glm::dvec3 l = glm::normalize(glm::dvec3(0.3, 0.2, 1.0));
  const CausticPath p = refractedLightPath(g, 1.0, x, l);
  ASSERT_TRUE(p.found);
  EXPECT_NEAR(p.irradianceGain, l.z, 1e-4);
  const glm::dvec3 onLine = x + l * glm::dot(p.corneaPoint - x, l);
  EXPECT_NEAR(glm::length(p.corneaPoint - onLine), 0.0, 1e-5);
  EXPECT_NEAR(p.transmission, 1.0, 1e-9);
}

TEST(PathOptics, CorneaFocusesOnAxisAsParaxialOptics) {
  // Light along the axis onto the iris centre: a single refracting surface of apex radius R
  // focuses at f' = n R / (n - 1) behind the apex; at the iris plane d behind it the beam's area
  // is ((f' - d) / f')^2 of the entry's, so the irradiance gain is its inverse. Transmission
  // at normal incidence 1 - ((n - 1) / (n + 1))^2.
  const EyeGeometry g;
  const double n = 1.336, R = g.corneaApexRadius, d = g.apexZ() - g.irisZ();
  const double f = n * R / (n - 1.0), expected = 1.0 / std::pow((f - d) / f, 2.0);
  const CausticPath p = refractedLightPath(g, n, glm::dvec3(0.0, 0.0, g.irisZ()), glm::dvec3(0, 0, 1));
  ASSERT_TRUE(p.found);
  EXPECT_NEAR(p.irradianceGain, expected, 0.01 * expected);
  EXPECT_GT(p.irradianceGain, 1.1);
  EXPECT_NEAR(p.transmission, 1.0 - std::pow((n - 1.0) / (n + 1.0), 2.0), 1e-6);
  // Light from the far side of the limbus: blocked by the sclera, no path.
  EXPECT_FALSE(refractedLightPath(g, n, glm::dvec3(4.5, 0.0, g.irisZ()), glm::normalize(glm::dvec3(-1, 0, 0.1))).found);
}

TEST(EnvironmentLightTest, PdfIntegratesToOneAndSamplesTheBrightTexel) {
  Image img(64, 32, 4);
  for (size_t i = 0; i < img.pixels.size(); i += 4) img.pixels[i] = img.pixels[i + 1] = img.pixels[i + 2] = 0.1f;
  float* sun = img.at(40, 10);
  sun[0] = sun[1] = sun[2] = 500.0f;
  const EnvironmentLight env(img, 30.0, 1.0);
  // Sum of pdf x solid angle over a fine grid of directions: 1.
  double integral = 0.0;
  const int N = 400;
  for (int j = 0; j < N; ++j)
    for (int i = 0; i < 2 * N; ++i) {
      const double u = (i + 0.5) / (2 * N), v = (j + 0.5) / N;
      const double dOmega = (2.0 * kPi / (2 * N)) * (kPi / N) * std::sin(v * kPi);
      integral += env.pdf(environmentToWorld(equirectDirection(u, v), 30.0)) * dOmega;
    }
  EXPECT_NEAR(integral, 1.0, 0.01);
  // The sun's texel gets its share of luminance x solid angle of the samples; their pdf matches
  // pdf(dir) and radiance(dir).
  const double sunSolid = 2.0 * kPi / 64 * (std::cos(kPi * 10 / 32) - std::cos(kPi * 11 / 32));
  const double sunFlux = 500.0 * sunSolid, share = sunFlux / (sunFlux + 0.1 * (4.0 * kPi - sunSolid));
  int inSun = 0;
  for (int k = 0; k < 1000; ++k) {
    glm::dvec3 d;
    double pdf;
    const glm::dvec3 L = env.sample((k + 0.5) / 1000.0, std::fmod(k * 0.618034, 1.0), d, pdf);
    EXPECT_NEAR(pdf, env.pdf(d), 1e-6 * pdf);
    EXPECT_NEAR(L.x, env.radiance(d).x, 1e-9);
    if (L.x > 100.0) ++inSun;
  }
  EXPECT_NEAR(inSun / 1000.0, share, 0.01);
  EXPECT_GT(share, 0.7);
}

TEST(LashStrands, CoverageIsDensityTimesWidthNearTheRoot) {
  // Straight strands (no spread) of width 0.1 mm every 1/2 mm: near the root (y = 0.05, the taper
  // 0.8 t^1.5 still small) a point along the lid lies on a strand about density x width = 20% of
  // the time; a tiny footprint makes coverage binary; the lower lid's cards are sparser (40%).
  LashStrandParams p;
  p.density = 2.0f;
  p.spread = 0.0f;
  p.thickness = 0.1f;
  int on = 0, onLower = 0, partial = 0;
  const int N = 20000;
  for (int i = 0; i < N; ++i) {
    const float x = 2.0f + 6.0f * float(i) / N;  // mm along a 10 mm card, away from its ends
    const float c = lashCoverage(glm::vec4(x, 0.05f, x / 10.0f, 1.0f), glm::vec2(1e-3f), p);
    const float cl = lashCoverage(glm::vec4(x, 0.05f, x / 10.0f, -1.0f), glm::vec2(1e-3f), p);
    on += c >= 0.5f;
    onLower += cl >= 0.5f;
    partial += c > 0.01f && c < 0.99f;
  }
  // Width at y = 0.05: 0.1 (1 - 0.8 (0.05 / len)^1.5), len 0.6..1: 0.097..0.099 mm.
  EXPECT_NEAR(double(on) / N, 2.0 * 0.098, 0.02);
  EXPECT_NEAR(double(onLower) / N, 2.0 * 0.4 * 0.8 * 0.098, 0.015);
  EXPECT_LT(partial, N / 100);
  // Beyond every strand's tip (y > 1), nothing.
  EXPECT_EQ(lashCoverage(glm::vec4(5.0f, 1.2f, 0.5f, 1.0f), glm::vec2(1e-3f), p), 0.0f);
}

TEST(PathTracerDeterminism, SameSeedSameImageAnyThreads) {
  Look look = furnaceLook({0, 0, 4});
  look.setI(P::light0_enabled, 1);
  look.setF(P::surface_specular_albedo, 1.0f);
  const SceneParts s = onePart(makeUvSphere(1.0f, 48, 24), ShadingModel::Generic);
  const EnvironmentMap env = makeStudioEnvironment(64);
  PathSettings one, three, other;
  one.threads = 1;
  three.threads = 3;
  other.seed = 2;
  PathTracer a(s, look, 24, 24, one, &env), b(s, look, 24, 24, three, &env), c(s, look, 24, 24, other, &env),
      d(s, look, 24, 24, one, &env);
  ASSERT_TRUE(a.addSamples(4));
  ASSERT_TRUE(b.addSamples(4));
  ASSERT_TRUE(c.addSamples(4));
  ASSERT_TRUE(d.addSamples(2));
  ASSERT_TRUE(d.addSamples(2));
  const Image ia = a.beauty(), ib = b.beauty(), ic = c.beauty(), id = d.beauty();
  EXPECT_EQ(ia.pixels, ib.pixels);
  EXPECT_NE(ia.pixels, ic.pixels);
  // Progressive passes give the same samples (summed in another order).
  for (size_t i = 0; i < ia.pixels.size(); ++i) EXPECT_NEAR(ia.pixels[i], id.pixels[i], 1e-5f * (1.0f + ia.pixels[i]));
  // A raised cancel flag stops the pass and keeps the earlier samples.
  std::atomic<bool> cancel{true};
  EXPECT_FALSE(a.addSamples(4, {}, &cancel));
  EXPECT_EQ(a.samplesDone(), 4);
  EXPECT_EQ(a.beauty().pixels, ia.pixels);
}

}  // namespace
}  // namespace eyetooth
