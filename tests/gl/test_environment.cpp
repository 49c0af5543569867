// Environment lighting (spec 1.1, 1.2.1, 1.3.1): the GPU's prefiltered cube maps against
// the CPU reference, which integrates the original equirect maps numerically in double
// precision (render/core/cpu_reference.h); white furnace; bad environment files; background.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <OpenImageIO/imageio.h>

#include "render/core/camera.h"
#include "render/core/cpu_reference.h"
#include "render/core/environment.h"
#include "render/core/params.h"
#include "render/core/preset.h"
#include "render/core/shading.h"
#include "tests/gl_test.h"
#include "tests/test_looks.h"
#include "tests/image_compare.h"

using namespace eyetooth;
using eyetooth::test::CompareOptions;
using eyetooth::test::compareImages;
namespace fs = std::filesystem;

namespace {

constexpr int kSize = 64;


// The look of these tests: the unit sphere under the environment only, linear output.
Look envLook(const std::string& path) {
  Look look = test::sphereLook();
  look.setI(P::post_tonemap, 0);
  look.setI(P::light0_enabled, 0);
  look[P::env_path].path = path;
  return look;
}

std::string tmpDir() {
  const std::string d = test::testOutputDir() + "/env_inputs";
  fs::create_directories(d);
  return d;
}

// A w x h equirect of constant radiance c, written as EXR (float RGBA via writeImage: half).
std::string writeUniformMap(const std::string& name, float c, int w = 64, int h = 32) {
  Image img(w, h, 4);
  for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = (i % 4 == 3) ? 1.0f : c;
  const std::string p = tmpDir() + "/" + name;
  writeImage(p, img);
  return p;
}

bool allFinite(const Image& img) {
  for (float x : img.pixels)
    if (!std::isfinite(x)) return false;
  return true;
}

}  // namespace

// ---- GPU vs CPU on each map of ../shared/hdri ---------------------------------------

class EnvironmentMaps : public test::GlTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(EnvironmentMaps, DiffuseAndSpecularMatchCpuReference) {
  const std::string path = std::string(EYETOOTH_SHARED_DIR) + "/hdri/" + GetParam() + ".exr";
  if (!fs::exists(path)) GTEST_SKIP() << path << " is not available";
  const EnvironmentMap map = loadEnvironmentMap(path);
  const EnvironmentReference ref(map.equirect);
  Renderer r(shaders());
  struct View { const char* name; const char* debugView; float k; float rotation; };
  const View views[] = {{"diffuse", "diffuse", 50.0f, 0.0f},
                        {"diffuse_rot90", "diffuse", 50.0f, 90.0f},
                        {"specular_k10", "specular", 10.0f, 0.0f},
                        {"specular_k50", "specular", 50.0f, 0.0f},
                        {"specular_k800", "specular", 800.0f, 0.0f}};
  for (const View& v : views) {
    Look look = envLook(path);
    ASSERT_EQ(applyOverride(std::string("shading.debug_view=") + v.debugView, look), "");
    look.setF(P::surface_specular_exponent, v.k);
    look.setF(P::env_rotation, v.rotation);
    r.render(look, kSize, kSize);
    ASSERT_EQ(r.environment().error(), "");
    const Image gpu = r.readLinear(look);
    ReferenceOptions o;
    o.diffuse = std::string(v.debugView) == "diffuse";
    o.specular = !o.diffuse;
    o.environment = &ref;
    const Image cpu = renderReferenceSphere(look, kSize, kSize, o);
    const auto mask = test::sphereInteriorMask(look, kSize, kSize);
    CompareOptions opt;
    opt.relative = true;
    // Errors are relative to the pixel's value, or to 10% of the image's mean over the
    // compared pixels where it is darker: the near-black reflections of a map's floor would
    // otherwise turn differences of 1e-4 into large relative ones.
    double mean = 0;
    size_t count = 0;
    for (size_t p = 0; p < mask.size(); ++p)
      if (mask[p]) { mean += cpu.pixels[p * 4 + 1]; ++count; }
    opt.relativeFloor = float(0.1 * mean / double(std::max<size_t>(count, 1)));
    // TOLERANCES (measured on the six maps; docs/ENVIRONMENT.md, "Accuracy"):
    // diffuse - E_d is a brute-force sum over 32^2 source faces (2.8 deg texels) stored at
    // 32^2, the CPU sums over 256x128 (1.4 deg). Mean error 0.1-0.5%. A sun (~3e4 in 1-2 map
    // pixels) moves by up to 1.4 deg, which changes its cosine weight by tan(theta) * 2.4%:
    // near the sun's terminator pixels reach 5-20%. 5% per pixel, at most 2% of pixels over.
    // specular - grid quadrature (k >= 64) or brute force (k < 64) per level, the blend of
    // the two levels around k (a mixture of two lobes, variance-matched), and bilinear
    // lookups with ~3.6 texels per lobe sigma. Mean error 0.3-2.0%, worst on studio.exr's
    // sharp-edged softboxes and at the reflections of suns. 10% per pixel, at most 6% over.
    opt.failThreshold = o.diffuse ? 0.05f : 0.10f;
    opt.maxFailFraction = o.diffuse ? 0.02f : 0.06f;
    auto res = compareImages(gpu, cpu, opt, std::string("env_") + GetParam() + "_" + v.name, &mask);
    EXPECT_TRUE(res.pass) << v.name << ": " << res.summary();
    // The mean catches systematic errors (a wrong k -> lobe mapping, a rotated map) that the
    // per-pixel thresholds would let through: measured at most 0.5% (diffuse), 2% (specular).
    EXPECT_LT(res.meanError, o.diffuse ? 0.01 : 0.03) << v.name;
    std::printf("%s %s: %s\n", GetParam(), v.name, res.summary().c_str());
    EXPECT_TRUE(allFinite(gpu));
  }
  const EnvironmentTiming& t = r.environment().timing();
  std::printf("%s: prefilter %.0f ms (upload %.0f, cube %.0f, E_d %.0f, E_k %.0f)\n", GetParam(), t.totalMs(),
              t.uploadMs, t.cubeMs, t.diffuseMs, t.specularMs);
  RecordProperty("prefilter_ms", int(t.totalMs()));
}

INSTANTIATE_TEST_SUITE_P(SharedHdri, EnvironmentMaps,
                         ::testing::Values("city", "courtyard", "interior", "studio", "sunrise", "sunset"),
                         [](const ::testing::TestParamInfo<const char*>& i) { return std::string(i.param); });

// ---- white furnace -------------------------------------------------------------------

using EnvironmentGl = test::GlTest;

TEST_F(EnvironmentGl, WhiteFurnaceDiffuseIsOne) {
  // Uniform radiance 1, alpha_d = 1, no specular: E_d = 1 everywhere (irradiance / pi).
  Look look = envLook(writeUniformMap("white.exr", 1.0f));
  look.setV3(P::surface_diffuse_albedo, glm::vec3(1.0f));
  look.setF(P::surface_specular_albedo, 0.0f);
  Renderer r(shaders());
  r.render(look, kSize, kSize);
  ASSERT_EQ(r.environment().error(), "");
  const Image gpu = r.readLinear(look);
  const auto mask = test::sphereInteriorMask(look, kSize, kSize);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x)
      if (mask[size_t(y) * kSize + x]) {
        for (int c = 0; c < 3; ++c) ASSERT_NEAR(gpu.at(x, y)[c], 1.0, 0.01) << x << "," << y;
      }
  const Image cpu = renderReferenceSphere(look, kSize, kSize);
  EXPECT_NEAR(cpu.at(kSize / 2, kSize / 2)[0], 1.0, 1e-6);
}

TEST_F(EnvironmentGl, WhiteFurnaceSpecularIsFresnelAtEveryLevel) {
  // E_k = 1 for a uniform map at every k: S = alpha_s F. Checks every level's normalisation
  // and the blend, on and between the stored k (2048 / 2^j).
  Look look = envLook(writeUniformMap("white.exr", 1.0f));
  ASSERT_EQ(applyOverride("shading.debug_view=specular", look), "");
  Renderer r(shaders());
  for (float k : {1.0f, 3.0f, 10.0f, 50.0f, 300.0f, 800.0f, 2000.0f}) {
    look.setF(P::surface_specular_exponent, k);
    r.render(look, kSize, kSize);
    const Image gpu = r.readLinear(look);
    const Image cpu = renderReferenceSphere(look, kSize, kSize, {false, true, nullptr});
    const auto mask = test::sphereInteriorMask(look, kSize, kSize);
    CompareOptions opt;
    opt.relative = true;
    opt.failThreshold = 0.01f;  // 1%: RGBA32F tables, RGBA16F target (2^-11)
    opt.maxFailFraction = 0.0f;
    auto res = compareImages(gpu, cpu, opt, "env_furnace_specular_k" + std::to_string(int(k)), &mask);
    EXPECT_TRUE(res.pass) << "k = " << k << ": " << res.summary();
  }
}

// ---- rotation, intensity, background --------------------------------------------------

TEST_F(EnvironmentGl, IntensityIsInStops) {
  Look look = envLook(writeUniformMap("white.exr", 1.0f));
  look.setV3(P::surface_diffuse_albedo, glm::vec3(0.5f));
  look.setF(P::surface_specular_albedo, 0.0f);
  look.setF(P::env_intensity, 2.0f);
  Renderer r(shaders());
  r.render(look, kSize, kSize);
  const Image img = r.readLinear(look);
  EXPECT_NEAR(img.at(kSize / 2, kSize / 2)[1], 0.5 * 4.0, 0.02);
  EXPECT_NEAR(img.at(0, 0)[1], 4.0, 0.04);  // background.mode = environment: the map x 2^2
  EXPECT_EQ(img.at(0, 0)[3], 0.0f);         // background alpha 0
}

TEST_F(EnvironmentGl, BackgroundModes) {
  Look look = envLook(writeUniformMap("half.exr", 0.5f));
  Renderer r(shaders());
  r.render(look, kSize, kSize);
  const float centre = r.readLinear(look).at(kSize / 2, kSize / 2)[0];
  EXPECT_NEAR(r.readLinear(look).at(1, 1)[0], 0.5, 0.005);
  ASSERT_EQ(applyOverride("background.mode=blurred", look), "");
  r.render(look, kSize, kSize);
  EXPECT_NEAR(r.readLinear(look).at(1, 1)[0], 0.5, 0.005);
  ASSERT_EQ(applyOverride("background.mode=color", look), "");
  ASSERT_EQ(applyOverride("background.color=0.1,0.2,0.3", look), "");
  r.render(look, kSize, kSize);
  const Image img = r.readLinear(look);
  EXPECT_NEAR(img.at(1, 1)[0], 0.1, 1e-3);
  EXPECT_NEAR(img.at(1, 1)[2], 0.3, 1e-3);
  EXPECT_FLOAT_EQ(img.at(kSize / 2, kSize / 2)[0], centre);  // the sphere is not painted over
  look.setI(P::env_enabled, 0);
  look.setI(P::background_mode, 0);
  r.render(look, kSize, kSize);
  EXPECT_NEAR(r.readLinear(look).at(1, 1)[1], 0.2, 1e-3);  // env off: background.color
}

TEST_F(EnvironmentGl, StudioIsTheDefaultAndPrefilterIsTimed) {
  Look look = test::sphereLook();
  look.setI(P::post_tonemap, 0);
  Renderer r(shaders());
  r.render(look, kSize, kSize);
  EXPECT_EQ(r.environment().sourceName(), "<studio>");
  EXPECT_GT(r.environment().timing().totalMs(), 0.0);
  std::printf("studio prefilter: %.0f ms\n", r.environment().timing().totalMs());
  const Image img = r.readLinear(look);
  EXPECT_TRUE(allFinite(img));
  EXPECT_GT(img.at(kSize / 2, kSize / 2)[0], 0.05f);
}

// ---- bad input ---------------------------------------------------------------------

TEST_F(EnvironmentGl, BadFilesKeepThePreviousEnvironment) {
  const std::string dir = tmpDir();
  const std::string good = writeUniformMap("good.exr", 0.75f);
  // truncated: a valid EXR cut in half
  const std::string big = writeUniformMap("big.exr", 0.3f, 256, 128);
  std::string bytes;
  { std::ifstream in(big, std::ios::binary); bytes.assign(std::istreambuf_iterator<char>(in), {}); }
  const std::string truncated = dir + "/truncated.exr";
  { std::ofstream o(truncated, std::ios::binary); o.write(bytes.data(), std::streamsize(bytes.size() / 2)); }
  const std::string text = dir + "/not_an_image.exr";
  { std::ofstream o(text); o << "this is not an image\n"; }
  const std::string empty = dir + "/empty.hdr";
  { std::ofstream o(empty); }
  const std::string zeroSize = dir + "/zero.hdr";
  { std::ofstream o(zeroSize, std::ios::binary); o << "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 0 +X 0\n"; }
  const std::string tooLarge = writeUniformMap("too_large.exr", 1.0f, kMaxEnvWidth + 2, 1);
  const std::string png = dir + "/map.png";
  writeImage(png, Image(8, 4, 4));
  const std::string missing = dir + "/does_not_exist.exr";
  const std::string unreadable = dir + "/unreadable.exr";
  fs::copy_file(good, unreadable, fs::copy_options::overwrite_existing);
  fs::permissions(unreadable, fs::perms::none);
  const bool root = std::ifstream(unreadable).good();  // root reads anything

  Look look = envLook(good);
  look.setF(P::surface_specular_albedo, 0.0f);
  Renderer r(shaders());
  r.render(look, kSize, kSize);
  ASSERT_EQ(r.environment().error(), "");
  const Image before = r.readLinear(look);
  std::vector<std::string> bad = {truncated, text, empty, zeroSize, tooLarge, png, missing, dir};
  if (!root) bad.push_back(unreadable);
  for (const std::string& p : bad) {
    look[P::env_path].path = p;
    r.render(look, kSize, kSize);
    const std::string& e = r.environment().error();
    EXPECT_NE(e.find(p), std::string::npos) << "error must name the file: '" << e << "'";
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    std::printf("%s\n", e.c_str());
    EXPECT_EQ(r.environment().sourceName(), good);
    const Image after = r.readLinear(look);
    EXPECT_EQ(after.pixels, before.pixels) << p << ": the previous environment must stay in use";
  }
  fs::permissions(unreadable, fs::perms::owner_all);
  // a failing first load falls back to the studio, never to nothing
  Renderer fresh(shaders());
  look[P::env_path].path = text;
  fresh.render(look, kSize, kSize);
  EXPECT_NE(fresh.environment().error(), "");
  EXPECT_EQ(fresh.environment().sourceName(), "<studio>");
}

TEST_F(EnvironmentGl, NonFiniteTexelsAreReplacedWithAWarning) {
  Image img(64, 32, 3);
  for (float& x : img.pixels) x = 1.0f;
  img.at(3, 3)[0] = std::nanf("");
  img.at(10, 20)[1] = INFINITY;
  img.at(40, 5)[2] = -INFINITY;
  // writeImage scrubs NaN/Inf, so this file is written with OIIO directly (float EXR).
  const std::string p = tmpDir() + "/nan.exr";
  {
    auto out = OIIO::ImageOutput::create(p);
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(img.width, img.height, 3, OIIO::TypeDesc::FLOAT);
    ASSERT_TRUE(out->open(p, spec) && out->write_image(OIIO::TypeDesc::FLOAT, img.pixels.data()) && out->close());
  }
  const EnvironmentMap map = loadEnvironmentMap(p);
  EXPECT_EQ(map.nonFiniteTexels, 3u);
  Look look = envLook(p);
  Renderer r(shaders());
  r.render(look, kSize, kSize);
  EXPECT_EQ(r.environment().error(), "");
  EXPECT_NE(r.environment().warning().find("3 NaN/Inf"), std::string::npos) << r.environment().warning();
  EXPECT_NE(r.environment().warning().find(p), std::string::npos);
  EXPECT_TRUE(allFinite(r.readLinear(look)));
  // the raw target too: no NaN in the environment textures can reach it
  Image raw(kSize, kSize, 4);
  glGetTextureImage(r.targets().linear.id(), 0, GL_RGBA, GL_FLOAT, GLsizei(raw.pixels.size() * 4), raw.pixels.data());
  EXPECT_TRUE(allFinite(raw));
}
