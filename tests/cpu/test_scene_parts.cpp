// The scene of parts without GL: the shading-model registry, part-name mapping,
// preset sections for blendshapes and parts, eye fitting, framing and the builder.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>
#include <filesystem>
#include <fstream>

#include <glm/gtc/matrix_transform.hpp>
#include <set>

#include "render/core/eye_model.h"
#include "render/core/framing.h"
#include "render/core/params.h"
#include "render/core/part_mapping.h"
#include "render/core/preset.h"
#include "render/core/scene_parts.h"
#include "render/core/shading_models.h"
#include "tests/test_files.h"

namespace eyetooth {
namespace {

TEST(ShadingModels, EveryModelOfTheIssueIsDeclaredOnceWithAUniqueId) {
  const std::vector<std::string> expected = {"skin",      "sclera",        "iris",      "cornea",  "teeth",  "gums",
                                             "tongue",    "eyelashes",     "eye_occlusion", "tear_film", "generic",
                                             "hidden"};
  std::set<int> ids;
  std::set<std::string> names;
  for (const auto& m : shadingModels()) {
    EXPECT_TRUE(ids.insert(m.materialId).second) << m.name;
    EXPECT_TRUE(names.insert(m.name).second) << m.name;
    EXPECT_NE(m.materialId, ET_MATERIAL_NONE) << m.name;
    EXPECT_LT(m.materialId, ET_MATERIAL_COUNT) << m.name;
    EXPECT_EQ(int(m.model), m.materialId) << m.name;
    EXPECT_EQ(shadingModelForMaterialId(m.materialId), &m);
    if (m.blend != BlendMode::None) {
      EXPECT_STRNE(m.shader, "") << m.name;
    }
  }
  EXPECT_EQ(names, std::set<std::string>(expected.begin(), expected.end()));
  EXPECT_EQ(shadingModelForMaterialId(ET_MATERIAL_NONE), nullptr);
}

TEST(ShadingModels, SkinNeverReceivesAoAndTheMouthAndEyesDo) {
  EXPECT_FALSE(shadingModelInfo(ShadingModel::Skin).receivesAo);
  EXPECT_FALSE(shadingModelInfo(ShadingModel::Eyelashes).receivesAo);
  for (ShadingModel m : {ShadingModel::Sclera, ShadingModel::Iris, ShadingModel::Teeth, ShadingModel::Gums})
    EXPECT_TRUE(shadingModelInfo(m).receivesAo) << shadingModelInfo(m).name;
  // The generated GLSL names exactly the receiving ids.
  const std::string glsl = shadingModelGlslDeclarations();
  EXPECT_NE(glsl.find("material == " + std::to_string(ET_MATERIAL_TEETH)), std::string::npos);
  EXPECT_EQ(glsl.find("material == " + std::to_string(ET_MATERIAL_SKIN) + " ||"), std::string::npos);
}

// Only the smooth diffuse normal maps skip the hardware's anisotropy (TextureFilter::Trilinear:
// a quarter of the skin's cost on llvmpipe); the specular normal, which carries the pores, and
// the colour maps keep shading.texture_anisotropy.
TEST(ShadingModels, OnlyTheDiffuseNormalMapsAreFilteredIsotropically) {
  for (const char* slot : {"normal_diffuse_r", "normal_diffuse_g", "normal_diffuse_b"}) {
    const TextureSlot* t = findTextureSlot(ShadingModel::Skin, slot);
    ASSERT_NE(t, nullptr) << slot;
    EXPECT_EQ(t->filter, TextureFilter::Trilinear) << slot;
  }
  for (const char* slot : {"normal_specular", "albedo", "specular"}) {
    const TextureSlot* t = findTextureSlot(ShadingModel::Skin, slot);
    ASSERT_NE(t, nullptr) << slot;
    EXPECT_EQ(t->filter, TextureFilter::Look) << slot;
  }
}

TEST(ShadingModels, SurfaceShadedModelsHaveTheirConstantsInTheTable) {
  for (const auto& m : shadingModels()) {
    if (std::string(m.shader) != "surface.frag") continue;
    for (const char* f : {".diffuse_albedo", ".specular_albedo", ".specular_exponent", ".ior"})
      EXPECT_TRUE(findParam(std::string(m.group) + f)) << m.name << f;
  }
}

struct MapCase {
  const char* material;
  const char* part;
  ShadingModel model;
};

TEST(PartMapping, EachNamingFamilyMapsToItsModel) {
  const MapCase cases[] = {
      // ICT-FaceKit
      {"M_Face", "", ShadingModel::Skin}, {"M_ScleraLeft", "", ShadingModel::Sclera},
      {"M_IrisRight", "", ShadingModel::Iris}, {"M_GumsTongue", "", ShadingModel::Gums},
      {"M_LacrimalFluid", "", ShadingModel::TearFilm}, {"M_EyeOcclusion", "", ShadingModel::EyeOcclusion},
      {"M_EyeLashes", "", ShadingModel::Eyelashes}, {"M_Teeth", "", ShadingModel::Teeth},
      // Character Creator
      {"Std_Skin_Head", "", ShadingModel::Skin}, {"Std_Eye_L", "", ShadingModel::Sclera},
      {"Std_Cornea_R", "", ShadingModel::Cornea}, {"Std_Upper_Teeth", "", ShadingModel::Teeth},
      {"Std_Tearline_L", "", ShadingModel::TearFilm}, {"Std_Eye_Occlusion_L", "", ShadingModel::EyeOcclusion},
      // MetaHuman
      {"head", "", ShadingModel::Skin}, {"eyeLeft", "", ShadingModel::Sclera}, {"eyeshell", "", ShadingModel::EyeOcclusion},
      {"eyeEdge", "", ShadingModel::TearFilm}, {"saliva", "", ShadingModel::TearFilm},
      {"eyelashes", "", ShadingModel::Eyelashes}, {"teeth", "", ShadingModel::Teeth},
      // Daz
      {"Lips", "", ShadingModel::Skin}, {"Irises", "", ShadingModel::Iris}, {"EyeMoisture", "", ShadingModel::TearFilm},
      {"Gums", "", ShadingModel::Gums}, {"Mouth", "", ShadingModel::Gums}, {"Cornea", "", ShadingModel::Cornea},
      // keywords, part names, and nothing
      {"", "UpperJaw_teeth_geo", ShadingModel::Teeth}, {"Material.001", "Tongue", ShadingModel::Tongue},
      {"Material.001", "Cube", ShadingModel::Generic}, {"left_eyebrow", "", ShadingModel::Eyelashes},
  };
  for (const auto& c : cases) {
    const PartAssignment a = mapPartName(c.material, c.part);
    EXPECT_EQ(int(a.model), int(c.model)) << c.material << " / " << c.part << ": " << a.source;
    EXPECT_FALSE(a.source.empty());
  }
}

TEST(PresetMeshSections, BlendshapesAndPartsRoundTripAndAreValidated) {
  Look look;
  ASSERT_EQ(applyOverride("blendshapes.mouthSmile_L=0.4", look), "");
  ASSERT_EQ(applyOverride("parts.M_Face.model=generic", look), "");
  ASSERT_EQ(applyOverride("parts.M_Face.visible=false", look), "");
  ASSERT_EQ(applyOverride("parts.M_Face.textures.albedo=face.png", look), "");
  EXPECT_FLOAT_EQ(look.blendshapes.at("mouthSmile_L"), 0.4f);
  EXPECT_EQ(look.parts.at("M_Face").model, "generic");
  EXPECT_EQ(look.parts.at("M_Face").visible, 0);
  const std::string text = serializePreset(look);
  Look back;
  ASSERT_TRUE(parsePreset(text, back).empty());
  EXPECT_TRUE(back == look);
  EXPECT_EQ(serializePreset(back), text);
  // The defaults write no "parts" section; their "blendshapes" are the default smile.
  EXPECT_EQ(serializePreset(Look()).find("\"parts\""), std::string::npos);
  EXPECT_EQ(Look().blendshapes, defaultBlendshapes());

  EXPECT_NE(applyOverride("parts.M_Face.model=skinn", look).find("did you mean 'skin'"), std::string::npos);
  EXPECT_NE(applyOverride("blendshapes.jawOpen=5", look), "");
  // Weights are plain decimals, as every other --set number: no hex, no inf, nothing past a float.
  for (const char* v : {"0x1", "inf", "nan", "1e39", "0.5x", ""})
    EXPECT_EQ(applyOverride(std::string("blendshapes.jawOpen=") + v, look),
              std::string("--set blendshapes.jawOpen: expected a number, got '") + v + "'") << v;
  ASSERT_EQ(applyOverride("blendshapes.jawOpen=1e-1", look), "");
  EXPECT_FLOAT_EQ(look.blendshapes.at("jawOpen"), 0.1f);
  EXPECT_NE(applyOverride("parts.M_Face.textures.albedoo=x.png", look).find("albedo"), std::string::npos);
  Look l2;
  auto problems = parsePreset(R"({"parts": {"M_Face": {"modle": "skin"}}, "blendshapes": {"a": "x"}})", l2);
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0].path, "parts.M_Face.modle");
  EXPECT_EQ(problems[1].path, "blendshapes.a");
}

TEST(SceneBuilder, GeneratedSourcesKeepRenderingAsParts) {
  SceneBuilder b;
  Look look;
  ASSERT_EQ(applyOverride("scene.model=eyes_teeth", look), "");
  const SceneParts& s = b.build(look);
  ASSERT_EQ(s.parts.size(), 4u);
  EXPECT_EQ(s.eyes.size(), 2u);
  EXPECT_EQ(s.parts[0].model, ShadingModel::Sclera);
  EXPECT_EQ(s.parts[2].model, ShadingModel::Teeth);
  EXPECT_EQ(s.parts[3].model, ShadingModel::Gums);
  EXPECT_EQ(s.parts[2].dentition, 0);
  EXPECT_TRUE(s.eyes[0].subjectRight);
  EXPECT_LT(s.eyes[0].centre.x, 0.0f);
  // A part override hides the gums.
  ASSERT_EQ(applyOverride("parts.gums.visible=false", look), "");
  EXPECT_FALSE(b.build(look).parts[3].visible);
  ASSERT_EQ(applyOverride("parts.nope.visible=false", look), "");
  EXPECT_FALSE(b.build(look).warnings.empty());
  Look sphere;
  ASSERT_EQ(applyOverride("scene.model=sphere", sphere), "");
  EXPECT_EQ(b.build(sphere).parts.at(0).model, ShadingModel::Generic);
}

TEST(Framing, ViewsFrameTheirLandmarks) {
  SceneBuilder b;
  Look look;
  ASSERT_EQ(applyOverride("scene.model=eyes_teeth", look), "");
  const SceneParts& s = b.build(look);
  Look l = look;
  ASSERT_EQ(applyView(s, "eye_right", 16.0f / 9.0f, l), "");
  EXPECT_NEAR(l.v3(P::camera_target).x, s.eyes[0].apex.x, 1e-3f);
  EXPECT_GT(l.v3(P::camera_position).z, l.v3(P::camera_target).z);
  const float dEye = glm::length(l.v3(P::camera_position) - l.v3(P::camera_target));
  ASSERT_EQ(applyView(s, "face", 16.0f / 9.0f, l), "");
  EXPECT_GT(glm::length(l.v3(P::camera_position) - l.v3(P::camera_target)), 2.0f * dEye);
  ASSERT_EQ(applyView(s, "profile", 16.0f / 9.0f, l), "");
  const glm::vec3 d = l.v3(P::camera_position) - l.v3(P::camera_target);
  EXPECT_LT(d.x, -0.99f * glm::length(d));  // from the subject's right side
  EXPECT_NE(applyView(s, "fase", 1.0f, l).find("did you mean 'face'"), std::string::npos);
}

}  // namespace
}  // namespace eyetooth

namespace eyetooth {
namespace {

// The table's camera default claims to be the default head's face view: keep it true.
TEST(DefaultScene, IsTheIctHeadFramedOnTheFaceWithTheTeethShowing) {
  Look look;
  SceneBuilder b;
  const SceneParts& s = b.build(look);
  EXPECT_EQ(s.parts.size(), 12u);
  EXPECT_EQ(s.eyes.size(), 2u);
  EXPECT_EQ(s.blendshapes.size(), 17u);
  Look framed = look;
  ASSERT_EQ(applyView(s, "face", 16.0f / 9.0f, framed), "");
  EXPECT_LT(glm::length(framed.v3(P::camera_position) - look.v3(P::camera_position)), 0.5f);
  EXPECT_LT(glm::length(framed.v3(P::camera_target) - look.v3(P::camera_target)), 0.5f);
  for (const auto& [name, w] : look.blendshapes)
    EXPECT_NE(std::find(s.blendshapes.begin(), s.blendshapes.end(), name), s.blendshapes.end()) << name;
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
}

// Teeth, gums and a tongue of its own (e.g. Character Creator's Std_Tongue) all get the fitted
// dentition: teeth.frag's scattering blend needs the arch cylinders.
TEST(DefaultScene, TeethGumsAndATongueShareTheFittedDentition) {
  Look look;
  ASSERT_EQ(applyOverride("parts.M_GumsTongue.model=tongue", look), "");
  SceneBuilder b;
  const SceneParts& s = b.build(look);
  ASSERT_EQ(s.dentitions.size(), 1u);
  int tongues = 0;
  for (const ScenePart& p : s.parts) {
    if (p.model == ShadingModel::Teeth || p.model == ShadingModel::Tongue) {
      EXPECT_EQ(p.dentition, 0) << p.name;
    }
    tongues += p.model == ShadingModel::Tongue;
  }
  EXPECT_EQ(tongues, 1);
}

}  // namespace
}  // namespace eyetooth

namespace eyetooth {
namespace {

// A preset called default renders the defaults: loading it gives exactly Look().
TEST(ShippedPresets, DefaultIsExactlyTheDefaultsAndOthersNameTheirScene) {
  Look fromFile;
  loadPresetFile(std::string(EYETOOTH_SOURCE_DIR) + "/presets/default.json", fromFile);
  EXPECT_TRUE(fromFile == Look());
  EXPECT_EQ(serializePreset(fromFile), serializePreset(Look()));
  // And it spells every one out (it is the reference an artist reads): the file is exactly what
  // `eyetooth preset defaults` prints, so a new parameter cannot be missing from it.
  std::ifstream in(std::string(EYETOOTH_SOURCE_DIR) + "/presets/default.json");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(nlohmann::json::parse(text.str()), nlohmann::json::parse(serializePreset(Look())))
      << "presets/default.json is not `eyetooth preset defaults`";
  for (const char* name : {"eyes-blue", "eyes-brown", "eyes-green", "eyes-grey", "eyes-hazel", "teeth-closeup",
                           "reference-sphere", "eyes-and-teeth"}) {
    Look l;
    loadPresetFile(std::string(EYETOOTH_SOURCE_DIR) + "/presets/" + name + ".json", l);
    EXPECT_NE(l.i(P::scene_model), Look().i(P::scene_model)) << name << " must say which scene it shows";
  }
}

}  // namespace
}  // namespace eyetooth

namespace eyetooth {
namespace {

// The editor imports a mesh on a worker (loadSceneAsset) and hands it to the builder
// (adoptAsset): the build then imports nothing. The file is gone by the time of the build, so
// an import there would fail; the parts are those of building from the file.
TEST(SceneBuilder, AnAdoptedAssetIsBuiltWithoutImporting) {
  testing::TempDir dir("scene-adopt");
  const std::string obj = dir / "head.obj";
  {
    std::ofstream f(obj);
    f << "v 0 0 0\nv 10 0 0\nv 0 10 0\nv 0 0 10\nusemtl M_Face\nf 1 2 3\nf 1 3 4\nusemtl M_Teeth\nf 1 2 4\n";
  }
  Look look;
  look[P::scene_mesh].path = obj;
  const SceneAssetRequest req = sceneAssetRequest(look);
  ASSERT_FALSE(req.key.empty());
  EXPECT_EQ(req.path, obj);
  SceneBuilder fromFile;
  const size_t parts = fromFile.build(look).parts.size();
  EXPECT_TRUE(fromFile.hasAsset(req.key));
  LoadedSceneAsset loaded = loadSceneAsset(req);
  std::filesystem::remove(obj);
  SceneBuilder adopted;
  EXPECT_FALSE(adopted.hasAsset(req.key));
  adopted.adoptAsset(std::move(loaded));
  EXPECT_TRUE(adopted.hasAsset(req.key));
  const SceneParts& s = adopted.build(look);  // would throw: the file is gone
  EXPECT_EQ(s.parts.size(), parts);
  EXPECT_NE(s.source.find("head.obj"), std::string::npos);
  // Generated scenes load no file; another file is another key.
  Look eyes;
  eyes.setI(P::scene_model, 1);
  EXPECT_TRUE(sceneAssetRequest(eyes).key.empty());
  Look other = look;
  other[P::scene_mesh].path = dir / "other.obj";
  EXPECT_NE(sceneAssetRequest(other).key, req.key);
  EXPECT_FALSE(adopted.hasAsset(sceneAssetRequest(other).key));
  EXPECT_THROW(adopted.build(other), std::exception) << "a missing file still fails a build";
}

}  // namespace
}  // namespace eyetooth
