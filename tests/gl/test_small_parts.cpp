// The small parts on the default ICT head (docs/SMALL_PARTS.md): procedural eyelashes are
// strands (a fraction of their cards, never a sheet) and never in the AO mask; the
// eye-occlusion gradient darkens towards the lids, not the middle of the eye; the tear film
// adds specular only; the tongue has its own material and colour; every new parameter moves
// the pixels it is about.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>

#include "render/core/framing.h"
#include "render/core/params.h"
#include "render/core/preset.h"
#include "render/core/scene_parts.h"
#include "tests/gl_test.h"

using namespace eyetooth;

namespace {

struct Frame {
  Image linear, material, diffuse, specular;
  int id(int x, int y) const { return int(material.at(x, y)[0] + 0.5f); }
};

class SmallParts : public test::GlTest {
protected:
  static constexpr int kW = 200, kH = 150;

  // The default head framed by `view`, linear (no tone map), small textures; the mouth open
  // for the mouth view (the default smile shows little of the tongue).
  Look framed(const std::string& view) {
    Look look;
    look.setI(P::eye_texture_size, 256);
    look.setI(P::post_tonemap, 0);
    if (view == "mouth") {
      EXPECT_EQ(applyOverride("blendshapes.jawOpen=0.6", look), "");
    }
    SceneBuilder b;
    EXPECT_EQ(applyView(b.build(look), view, float(kW) / float(kH), look), "") << view;
    return look;
  }

  Frame render(const Look& look) {
    r_.render(look, kW, kH);
    return {r_.readLinear(look), r_.readAov(Aov::MaterialId, look), r_.readAov(Aov::Diffuse, look),
            r_.readAov(Aov::Specular, look)};
  }

  static int count(const Frame& f, int material) {
    int n = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) n += f.id(x, y) == material;
    return n;
  }

  // Sum of |a - b| over the pixels where `where` (of frame a) holds.
  static double difference(const Frame& a, const Frame& b, const std::function<bool(int, int)>& where) {
    double d = 0.0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x)
        if (where(x, y))
          for (int c = 0; c < 3; ++c) d += std::abs(a.linear.at(x, y)[c] - b.linear.at(x, y)[c]);
    return d;
  }

  Renderer r_{shaders()};
};

TEST_F(SmallParts, LashesAreStrandsNotSheets) {
  Look look = framed("eye_right");
  const Frame lashes = render(look);
  Look sheets = look;  // the same cards drawn opaque by the generic model
  ASSERT_EQ(applyOverride("parts.M_EyeLashes.model=generic", sheets), "");
  const Frame cards = render(sheets);
  const int strands = count(lashes, ET_MATERIAL_EYELASHES), sheet = count(cards, ET_MATERIAL_GENERIC);
  EXPECT_GT(sheet, 500);
  // Strands cover part of their cards: more than a trace, far less than the sheet.
  EXPECT_GT(strands, sheet / 20);
  EXPECT_LT(strands, sheet * 6 / 10);
  // ... and they are dark: the mean lash pixel is darker than the mean skin pixel.
  double lash = 0.0, skin = 0.0;
  int nSkin = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const float* p = lashes.linear.at(x, y);
      const double l = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
      if (lashes.id(x, y) == ET_MATERIAL_EYELASHES) lash += l;
      if (lashes.id(x, y) == ET_MATERIAL_SKIN) skin += l, ++nSkin;
    }
  ASSERT_GT(nSkin, 0);
  EXPECT_LT(lash / std::max(strands, 1), 0.5 * skin / nSkin);
}

TEST_F(SmallParts, LashPixelsAreBitIdenticalWithAndWithoutAo) {
  Look on = framed("eye_right");
  const Frame a = render(on);
  Look off = on;
  off.setI(P::ao_enabled, 0);
  const Frame b = render(off);
  int n = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      if (a.id(x, y) != ET_MATERIAL_EYELASHES) continue;
      ++n;
      for (int c = 0; c < 3; ++c) ASSERT_EQ(a.linear.at(x, y)[c], b.linear.at(x, y)[c]) << x << "," << y;
    }
  EXPECT_GT(n, 100);
  // AO does change the eye and mouth: the comparison can fail.
  EXPECT_GT(difference(a, b, [&](int x, int y) { return a.id(x, y) == ET_MATERIAL_SCLERA; }), 0.0);
}

TEST_F(SmallParts, EyeOcclusionDarkensTowardsTheLidsMoreThanInTheMiddle) {
  Look with = framed("eye_right");
  const Frame a = render(with);
  Look without = with;
  ASSERT_EQ(applyOverride("parts.M_EyeOcclusion.visible=false", without), "");
  ASSERT_EQ(applyOverride("parts.M_EyeBlend.visible=false", without), "");
  const Frame b = render(without);
  // Per row of the eye: the ratio with/without at the row's eye pixels. The rows nearest the
  // lids (top and bottom of the eye's rows) are darker than the middle row.
  std::map<int, std::pair<double, int>> rows;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const int m = a.id(x, y);
      if (m != ET_MATERIAL_SCLERA && m != ET_MATERIAL_IRIS && m != ET_MATERIAL_CORNEA) continue;
      const double q = b.linear.at(x, y)[1];
      if (q <= 1e-6) continue;
      rows[y].first += a.linear.at(x, y)[1] / q;
      ++rows[y].second;
    }
  ASSERT_GT(rows.size(), 10u);
  const int top = rows.begin()->first, bottom = rows.rbegin()->first, mid = (top + bottom) / 2;
  auto ratio = [&](int y) { return rows[y].first / std::max(rows[y].second, 1); };
  EXPECT_LT(ratio(top + 1), ratio(mid) - 0.1);
  EXPECT_LT(ratio(bottom - 1), ratio(mid) - 0.05);
  EXPECT_GT(ratio(mid), 0.9);  // the middle of the eye stays nearly as bright
}

TEST_F(SmallParts, TearFilmAddsSpecularOnlyAlongTheLids) {
  Look with = framed("eye_right");
  with.setI(P::ao_enabled, 0);  // the composite multiplies the beauty over the eye by AO, not the AOVs
  const Frame a = render(with);
  Look without = with;
  ASSERT_EQ(applyOverride("parts.M_LacrimalFluid.visible=false", without), "");
  const Frame b = render(without);
  int wet = 0, wetBelow = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      for (int c = 0; c < 3; ++c) {
        ASSERT_EQ(a.diffuse.at(x, y)[c], b.diffuse.at(x, y)[c]) << "diffuse changed at " << x << "," << y;
        // What the film adds to the beauty is what it adds to the specular AOV.
        const float added = a.linear.at(x, y)[c] - b.linear.at(x, y)[c];
        const float spec = a.specular.at(x, y)[c] - b.specular.at(x, y)[c];
        ASSERT_GE(added, -1e-6f) << x << "," << y;
        // Half-float targets: 2^-11 relative steps on the beauty and the AOV.
        ASSERT_NEAR(added, spec, 1e-4f + 1e-3f * (std::abs(a.linear.at(x, y)[c]) + std::abs(spec))) << x << "," << y;
      }
      if (a.linear.at(x, y)[1] - b.linear.at(x, y)[1] > 1e-3f) ++wet, wetBelow += y > kH / 2;
    }
  EXPECT_GT(wet, 30);  // a visible wet line, ...
  EXPECT_GT(wetBelow, 10);  // ... including along the lower lid (image rows below the middle)
}

TEST_F(SmallParts, TheTongueHasItsOwnMaterialAndColour) {
  Look look = framed("mouth");
  const Frame f = render(look);
  EXPECT_GT(count(f, ET_MATERIAL_TONGUE), 50);
  EXPECT_GT(count(f, ET_MATERIAL_GUMS), 20);
  Look red = look;
  ASSERT_EQ(applyOverride("tongue.diffuse_albedo=0.6,0.05,0.05", red), "");
  const Frame g = render(red);
  const double onTongue = difference(f, g, [&](int x, int y) { return f.id(x, y) == ET_MATERIAL_TONGUE; });
  const double onGums = difference(f, g, [&](int x, int y) { return f.id(x, y) == ET_MATERIAL_GUMS; });
  EXPECT_GT(onTongue, 0.5);
  EXPECT_EQ(onGums, 0.0);
}

struct ParamCase {
  const char* view;
  const char* set;
  int material;  // the pixels it must move (of the unchanged frame)
};

TEST_F(SmallParts, EveryNewParameterMovesItsPixels) {
  const ParamCase cases[] = {
      {"eye_right", "eyelashes.density=3", ET_MATERIAL_EYELASHES},
      {"eye_right", "eyelashes.thickness=0.2", ET_MATERIAL_EYELASHES},
      {"eye_right", "eyelashes.spread=0.1", ET_MATERIAL_EYELASHES},
      {"eye_right", "eyelashes.diffuse_albedo=0.2,0.1,0.05", ET_MATERIAL_EYELASHES},
      {"eye_right", "eyelashes.specular_albedo=1", ET_MATERIAL_EYELASHES},
      {"eye_right", "eyelashes.specular_exponent=5", ET_MATERIAL_EYELASHES},
      {"eye_right", "eyelashes.ior=1.9", ET_MATERIAL_EYELASHES},
      {"eye_right", "eye_occlusion.strength=0.9", ET_MATERIAL_SCLERA},
      {"eye_right", "eye_occlusion.softness=0.2", ET_MATERIAL_SCLERA},
      {"eye_right", "eye_occlusion.lower_lid=1", ET_MATERIAL_SCLERA},
      {"eye_right", "tear_film.specular_albedo=0.3", ET_MATERIAL_SKIN},
      {"eye_right", "tear_film.specular_exponent=50", ET_MATERIAL_SKIN},
      {"eye_right", "tear_film.ior=1.8", ET_MATERIAL_SKIN},
      {"mouth", "tongue.specular_albedo=0.1", ET_MATERIAL_TONGUE},
      {"mouth", "tongue.specular_exponent=10", ET_MATERIAL_TONGUE},
      {"mouth", "tongue.ior=1.9", ET_MATERIAL_TONGUE},
      {"mouth", "tongue.scatter_blend=1", ET_MATERIAL_TONGUE},
      {"mouth", "gums.scatter_blend=1", ET_MATERIAL_GUMS},
      {"mouth", "gums.color=0.6,0.3,0.3", ET_MATERIAL_GUMS},
  };
  std::map<std::string, Frame> base;
  for (const ParamCase& c : cases) {
    // The scattering blends shade only parts without baked maps (the shipped bake replaces them).
    const bool unbaked = std::string(c.set).find("scatter_blend") != std::string::npos;
    auto start = [&]() {
      Look l = framed(c.view);
      if (unbaked) l.setI(P::bake_use, 0);
      return l;
    };
    const std::string key = std::string(c.view) + (unbaked ? "|unbaked" : "");
    if (!base.count(key)) base[key] = render(start());
    const Frame& ref = base[key];
    Look look = start();
    ASSERT_EQ(applyOverride(c.set, look), "") << c.set;
    const Frame f = render(look);
    // Lash pixels may move (density, thickness, spread): compare where either frame has the material.
    const double d = difference(ref, f, [&](int x, int y) { return ref.id(x, y) == c.material || f.id(x, y) == c.material; });
    EXPECT_GT(d, 0.01) << c.set;
  }
}

}  // namespace
