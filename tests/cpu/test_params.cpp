// The look parameter table: well-formed rows, parsing and formatting, curves.
#include <gtest/gtest.h>

#include <set>

#include "render/core/params.h"

using namespace eyetooth;

TEST(Params, EveryRowIsWellFormed) {
  std::set<std::string> names;
  for (const auto& d : paramTable()) {
    EXPECT_TRUE(names.insert(d.name).second) << "duplicate " << d.name;
    EXPECT_EQ(d.name, d.group + "." + d.field);
    EXPECT_FALSE(d.help.empty()) << d.name;
    EXPECT_EQ(validateParamValue(*findParam(d.name), d.def), "") << d.name << " default out of its own range";
    for (char c : d.name) {
      EXPECT_TRUE(std::islower(c) || std::isdigit(c) || c == '_' || c == '.') << d.name;
    }
    if (d.type == ParamType::Enum) {
      EXPECT_GE(d.options.size(), 1u) << d.name;
    }
  }
  EXPECT_EQ(int(paramTable().size()), kParamCount);
}

TEST(Params, IdsMatchNames) {
  EXPECT_EQ(paramDesc(P::camera_fov).name, "camera.fov");
  EXPECT_EQ(paramDesc(P::post_tonemap).name, "post.tonemap");
  EXPECT_EQ(*findParam("surface.specular_exponent"), P::surface_specular_exponent);
  EXPECT_FALSE(findParam("surface.nope").has_value());
}

TEST(Params, SuggestsCloseNames) {
  EXPECT_EQ(suggestParam("camera.fvo"), "camera.fov");
  EXPECT_EQ(suggestParam("surface.specular_exponant"), "surface.specular_exponent");
  EXPECT_EQ(suggestParam("zzzzzzzzzzzzzzzzzzzz.qqqqqqqqq"), "");
}

TEST(Params, ParseAndFormatRoundTrip) {
  for (const auto& d : paramTable()) {
    const P id = *findParam(d.name);
    ParamValue v;
    ASSERT_EQ(parseParamValue(id, formatParamValue(id, d.def), v), "") << d.name;
    EXPECT_EQ(v, d.def) << d.name;
  }
}

TEST(Params, ParseRejectsBadValues) {
  ParamValue v;
  EXPECT_NE(parseParamValue(P::camera_fov, "abc", v), "");
  EXPECT_NE(parseParamValue(P::camera_fov, "500", v).find("out of range"), std::string::npos);
  EXPECT_NE(parseParamValue(P::camera_fov, "nan", v), "");
  EXPECT_NE(parseParamValue(P::camera_fov, "inf", v), "");
  EXPECT_NE(parseParamValue(P::post_tonemap, "aces", v).find("filmic"), std::string::npos);
  EXPECT_NE(parseParamValue(P::camera_position, "1,2", v), "");
  EXPECT_NE(parseParamValue(P::light0_enabled, "maybe", v), "");
  EXPECT_EQ(parseParamValue(P::camera_position, "1, 2, 3", v), "");
  EXPECT_EQ(v.v, glm::vec3(1, 2, 3));
}

TEST(Params, LookResetsToDefaults) {
  Look l;
  l.setF(P::camera_fov, 45);
  l.setF(P::post_exposure, 2);
  EXPECT_FALSE(l.isDefault(P::camera_fov));
  l.reset(P::camera_fov);
  EXPECT_TRUE(l.isDefault(P::camera_fov));
  l.resetGroup("post");
  EXPECT_EQ(l, Look());
}

TEST(Params, MonotoneCurveInterpolates) {
  const Curve c = {{0, 1}, {0.5f, 0.9f}, {1, 0.2f}};
  EXPECT_FLOAT_EQ(evalCurve(c, 0), 1);
  EXPECT_FLOAT_EQ(evalCurve(c, 0.5f), 0.9f);
  EXPECT_FLOAT_EQ(evalCurve(c, 1), 0.2f);
  EXPECT_FLOAT_EQ(evalCurve(c, -1), 1);
  EXPECT_FLOAT_EQ(evalCurve(c, 2), 0.2f);
  float prev = 2;
  for (float x = 0; x <= 1; x += 0.01f) {  // monotone data gives a monotone curve: no overshoot
    const float y = evalCurve(c, x);
    EXPECT_LE(y, prev + 1e-6f);
    EXPECT_GE(y, 0.2f - 1e-6f);
    prev = y;
  }
}

TEST(Params, SampledCurveEqualsPointEvaluation) {
  const Curve c = paramDesc(P::iris_darkening).def.curve;
  float s[17];
  sampleCurve(c, 17, s);
  for (int i = 0; i < 17; ++i) EXPECT_FLOAT_EQ(s[i], evalCurve(c, i / 16.0f)) << i;
}

TEST(Params, GlslDeclarationsCoverEveryUniformParameter) {
  const std::string glsl = lookGlslDeclarations();
  for (const auto& d : paramTable()) {
    if (d.type == ParamType::Path) continue;
    const std::string member = d.type == ParamType::Curve ? " " + d.field + "[ET_CURVE_SAMPLES];" : " " + d.field + ";";
    EXPECT_NE(glsl.find(member), std::string::npos) << d.name;
    EXPECT_NE(glsl.find("uniform Look_" + d.group + " " + d.group + ";"), std::string::npos) << d.group;
  }
  EXPECT_NE(glsl.find("#define POST_TONEMAP_FILMIC 1"), std::string::npos);
}
