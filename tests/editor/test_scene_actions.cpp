// The editor's scene actions (app/editor/scene_actions.h) without a window: a small OBJ the
// test writes (M_Face + M_Teeth) built by the GL-free SceneBuilder, as the viewport's
// Renderer would build it, then the Parts and Blendshapes panels' edits, views, picking,
// opening meshes and what a mesh that cannot be loaded leaves behind.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

#include "app/editor/editor_actions.h"
#include "app/editor/scene_actions.h"
#include "render/core/camera.h"
#include "render/core/preset.h"
#include "tests/test_files.h"

using namespace eyetooth;
using namespace eyetooth::editor;
namespace fs = std::filesystem;

namespace {

// A folder of this process's own, removed at exit: ctest runs each test as a process of its
// own, two at a time, and a mesh or preset rewritten by one while another reads (maps) it
// fails the reader (once a SIGBUS).
fs::path tempDir() {
  static const eyetooth::testing::TempDir dir("editor-scene");
  return dir.dir;
}

// A 24 cm curved "face" grid (material M_Face) and a small arc of "teeth" (M_Teeth) in front of it.
std::string writeTwoPartObj() {
  const fs::path obj = tempDir() / "two.obj";
  std::ofstream mtl(tempDir() / "two.mtl");
  mtl << "newmtl M_Face\nKd 0.8 0.6 0.5\nnewmtl M_Teeth\nKd 0.9 0.9 0.85\n";
  std::ofstream o(obj);
  o << "mtllib two.mtl\n";
  int base = 1;
  auto grid = [&](const char* mat, int n, auto pos) {
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        const glm::vec3 p = pos(float(i) / n, float(j) / n);
        o << "v " << p.x << " " << p.y << " " << p.z << "\n";
      }
    o << "usemtl " << mat << "\n";
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int a = base + j * (n + 1) + i;
        o << "f " << a << " " << a + 1 << " " << a + n + 2 << " " << a + n + 1 << "\n";
      }
    base += (n + 1) * (n + 1);
  };
  grid("M_Face", 8, [](float u, float w) {
    return glm::vec3(20 * (u - 0.5f), 24 * (w - 0.5f), 6 * std::cos((u - 0.5f) * 2.5f));
  });
  grid("M_Teeth", 5, [](float u, float w) {
    return glm::vec3(3 * std::sin((u - 0.5f) * 2), -5 + 2 * (w - 0.5f), 7.5f + 1.5f * std::cos((u - 0.5f) * 2));
  });
  return obj.string();
}

// What the viewport does (syncScene, viewport.cpp's hooks on its Renderer) with the GL-free
// builder: `load` replaces the worker's import when set.
SceneBuildHooks hooksFor(SceneBuilder& b) {
  SceneBuildHooks h;
  h.hasAsset = [&b](const std::string& key) { return b.hasAsset(key); };
  h.adoptAsset = [&b](LoadedSceneAsset l) { b.adoptAsset(std::move(l)); };
  h.build = [&b](const Look& look) -> const SceneParts& { return b.build(look); };
  return h;
}

// Frames until the scene is built: an import runs on the worker meanwhile.
void sync(EditorState& s, SceneBuilder& b) {
  BackgroundJob<LoadedSceneAsset> imports;
  const SceneBuildHooks h = hooksFor(b);
  for (int frame = 0;; ++frame) {
    syncScene(s, imports, h);
    if (s.scene.loadingMesh.empty()) return;
    ASSERT_LT(frame, 60000) << "the import never finished";
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

struct Fixture : ::testing::Test {
  EditorState s;
  SceneBuilder builder;
  std::string obj = writeTwoPartObj();
  void SetUp() override {
    s.scene.aspect = 1.5f;
    startWithMesh(s, obj);
    sync(s, builder);
    ASSERT_TRUE(s.scene.built) << s.scene.error;
  }
};

using SceneActions = Fixture;

}  // namespace

TEST_F(SceneActions, StartingWithAMeshFramesItAndLeavesTheDocumentClean) {
  EXPECT_EQ(s.doc.look().path(P::scene_mesh), fs::absolute(obj).lexically_normal().string());
  EXPECT_EQ(s.scene.parts.parts.size(), 2u);
  EXPECT_EQ(findPart(s.scene, "M_Teeth"), 1);
  EXPECT_NE(s.doc.look().v3(P::camera_position), Look().v3(P::camera_position));  // framed on the face
  EXPECT_FALSE(s.doc.dirty());
  EXPECT_EQ(s.doc.history().undoSteps(), 0u);
  EXPECT_NE(s.message.find("2 parts"), std::string::npos) << s.message;
}

TEST_F(SceneActions, AShadingModelIsOneUndoStepAndTheMappedModelClearsTheOverride) {
  ASSERT_EQ(s.scene.parts.parts[1].model, ShadingModel::Teeth);
  setPartModel(s, "M_Teeth", ShadingModel::Skin);
  EXPECT_EQ(s.doc.look().parts.at("M_Teeth").model, "skin");
  EXPECT_EQ(s.doc.history().undoSteps(), 1u);
  EXPECT_TRUE(s.doc.dirty());
  sync(s, builder);
  EXPECT_EQ(s.scene.parts.parts[1].model, ShadingModel::Skin);
  EXPECT_EQ(mappedModel(s.scene, s.scene.parts.parts[1]), ShadingModel::Teeth);
  setPartModel(s, "M_Teeth", ShadingModel::Teeth);  // the mapped one again: no override left
  EXPECT_EQ(s.doc.look().parts.count("M_Teeth"), 0u);
  EXPECT_EQ(s.doc.history().undoSteps(), 2u);
  ASSERT_TRUE(s.doc.undo());
  EXPECT_EQ(s.doc.look().parts.at("M_Teeth").model, "skin");
}

TEST_F(SceneActions, TheOverrideIsSavedInThePreset) {
  setPartModel(s, "M_Teeth", ShadingModel::Gums);
  setPartTexture(s, "M_Face", "albedo", "face.png");
  const std::string path = (tempDir() / "parts.json").string();
  ASSERT_TRUE(savePreset(s, path));
  Look back;
  loadPresetFile(path, back);
  EXPECT_EQ(back.parts.at("M_Teeth").model, "gums");
  // The new document's relative name meant the working directory; the saved preset names the
  // same file from its own folder.
  EXPECT_EQ(fs::path(resolveLookPath(back, back.parts.at("M_Face").textures.at("albedo"))).lexically_normal(),
            fs::absolute("face.png").lexically_normal());
  setPartTexture(s, "M_Face", "albedo", "");
  EXPECT_EQ(s.doc.look().parts.count("M_Face"), 0u);
}

TEST_F(SceneActions, IsolateHidesTheOthersAndRestoresWhatWasShown) {
  setPartVisible(s, "M_Face", false);
  EXPECT_EQ(s.doc.look().parts.at("M_Face").visible, 0);
  const Look before = s.doc.look();
  toggleIsolate(s, "M_Teeth");
  EXPECT_TRUE(partIsolated(s, "M_Teeth"));
  EXPECT_EQ(s.doc.look().parts.at("M_Face").visible, 0);
  toggleIsolate(s, "M_Face");  // isolating another part keeps what the first isolate saved
  EXPECT_TRUE(partIsolated(s, "M_Face"));
  EXPECT_EQ(s.doc.look().parts.at("M_Teeth").visible, 0);
  EXPECT_NE(s.doc.look().parts.at("M_Face").visible, 0);
  toggleIsolate(s, "M_Face");
  EXPECT_FALSE(partIsolated(s, "M_Face"));
  EXPECT_EQ(s.doc.look(), before);  // M_Face hidden again, M_Teeth as it was
  // Hide, isolate M_Face, restore: isolating M_Teeth changed nothing (M_Face was hidden already).
  EXPECT_EQ(s.doc.history().undoSteps(), 3u);
  setPartVisible(s, "M_Face", true);
  EXPECT_EQ(s.doc.look().parts.count("M_Face"), 0u);  // shown is the default: no override
}

TEST_F(SceneActions, AnIsolateTakenBackByUndoIsIsolatedAfresh) {
  toggleIsolate(s, "M_Teeth");
  ASSERT_TRUE(s.doc.undo());
  EXPECT_FALSE(partIsolated(s, "M_Teeth"));
  toggleIsolate(s, "M_Teeth");
  EXPECT_TRUE(partIsolated(s, "M_Teeth"));
}

TEST_F(SceneActions, BlendshapeWeightsClampAndReset) {
  Look l = s.doc.look();
  setBlendshapeWeight(l, "jawOpen", 5.0f);
  EXPECT_EQ(l.blendshapes.at("jawOpen"), kMaxBlendshapeWeight);
  setBlendshapeWeight(l, "jawOpen", -4.0f);
  EXPECT_EQ(l.blendshapes.at("jawOpen"), kMinBlendshapeWeight);
  setBlendshapeWeight(l, "jawOpen", 0.0f);
  EXPECT_EQ(l.blendshapes.count("jawOpen"), Look().blendshapes.count("jawOpen"));  // a default's 0 is kept
  setBlendshapeWeight(l, "smile", 0.4f);
  setBlendshapeWeight(l, "smile", 0.0f);
  EXPECT_EQ(l.blendshapes.count("smile"), 0u);
  setBlendshapeWeight(l, "smile", 0.4f);
  s.doc.applyLook(l);
  resetBlendshapes(s);
  EXPECT_EQ(s.doc.look().blendshapes, Look().blendshapes);
  EXPECT_EQ(s.doc.history().undoSteps(), 2u);
}

TEST_F(SceneActions, ViewsAreOneUndoStepAndUnknownNamesAnError) {
  const glm::vec3 before = s.doc.look().v3(P::camera_position);
  EXPECT_EQ(frameView(s, "profile"), "");
  EXPECT_NE(s.doc.look().v3(P::camera_position), before);
  EXPECT_EQ(s.doc.history().undoSteps(), 1u);
  EXPECT_NE(frameView(s, "profil").find("did you mean 'profile'"), std::string::npos);
  EXPECT_EQ(s.doc.history().undoSteps(), 1u);
}

TEST_F(SceneActions, PickingSelectsTheNearestPartAndAgainTheOneBehind) {
  // Straight at the teeth from the front: the teeth (z ~ 9 cm) are in front of the face.
  const glm::vec3 o(0.0f, -50.0f, 1000.0f), d(0, 0, -1);
  pickPartAt(s, o, d, glm::vec2(100, 100));
  EXPECT_EQ(s.scene.selected, "M_Teeth");
  pickPartAt(s, o, d, glm::vec2(100, 101));  // the same place: the part behind
  EXPECT_EQ(s.scene.selected, "M_Face");
  pickPartAt(s, o, d, glm::vec2(300, 300));  // elsewhere: the nearest again
  EXPECT_EQ(s.scene.selected, "M_Teeth");
  pickPartAt(s, glm::vec3(5000, 0, 1000), d, glm::vec2(10, 10));
  EXPECT_EQ(s.scene.selected, "");
  EXPECT_EQ(s.doc.history().undoSteps(), 0u);  // selecting is not an edit
}

TEST_F(SceneActions, AMissingMeshIsTakenBackAndTheSceneKept) {
  setPartModel(s, "M_Teeth", ShadingModel::Skin);
  sync(s, builder);
  const Look good = s.doc.look();
  openMesh(s, (tempDir() / "missing.obj").string());
  sync(s, builder);
  EXPECT_EQ(s.doc.look(), good);
  EXPECT_EQ(s.doc.history().undoSteps(), 1u);  // the failed open left no step
  EXPECT_TRUE(s.messageIsError);
  EXPECT_NE(s.message.find("missing.obj"), std::string::npos) << s.message;
  EXPECT_EQ(s.scene.parts.parts.size(), 2u);
  EXPECT_EQ(s.scene.parts.parts[1].model, ShadingModel::Skin);
}

TEST_F(SceneActions, AFileThatIsNotAMeshIsTakenBackToo) {
  const fs::path bad = tempDir() / "not-a-mesh.obj";
  std::ofstream(bad) << "this is not an obj file\nf 1 2 99\n";
  const Look good = s.doc.look();
  Look l = good;
  l[P::scene_mesh].path = bad.string();
  l.setF(P::post_exposure, 1.0f);  // the same edit changes something else too: that stays
  s.doc.applyLook(l);
  sync(s, builder);
  EXPECT_EQ(s.doc.look().path(P::scene_mesh), good.path(P::scene_mesh));
  EXPECT_EQ(s.doc.look().f(P::post_exposure), 1.0f);
  EXPECT_TRUE(s.messageIsError);
  ASSERT_TRUE(s.doc.undo());
  EXPECT_EQ(s.doc.look(), good);
}

TEST_F(SceneActions, APresetWhoseMeshFailsIsNotOpened) {
  const fs::path preset = tempDir() / "bad-mesh.json";
  std::ofstream(preset) << R"({"scene": {"mesh": "nowhere.obj"}, "post": {"exposure": 2}})";
  setPartModel(s, "M_Teeth", ShadingModel::Skin);
  const Look good = s.doc.look();
  ASSERT_TRUE(openPreset(s, preset.string()));
  sync(s, builder);
  EXPECT_EQ(s.doc.look(), good);
  EXPECT_EQ(s.doc.path(), "");
  EXPECT_EQ(s.doc.history().undoSteps(), 1u);
  EXPECT_NE(s.message.find("bad-mesh.json"), std::string::npos) << s.message;
}

TEST_F(SceneActions, OpeningAMeshDropsOverridesOfPartsItDoesNotHave) {
  Look l = s.doc.look();
  l.parts["M_Gone"].model = "skin";
  l.blendshapes["gone"] = 0.5f;
  s.doc.applyLook(l);
  openMesh(s, obj);
  sync(s, builder);
  EXPECT_EQ(s.doc.look().parts.count("M_Gone"), 0u);
  EXPECT_EQ(s.doc.look().blendshapes.count("gone"), 0u);
  for (const auto& [name, w] : Look().blendshapes) EXPECT_EQ(s.doc.look().blendshapes.at(name), w) << name;
  // The same mesh again changes no path: the pruning and framing are a step of their own.
  EXPECT_EQ(s.doc.history().undoSteps(), 2u);
  ASSERT_TRUE(s.doc.undo());
  EXPECT_EQ(s.doc.look(), l);
}

TEST_F(SceneActions, OpeningAnotherMeshAndItsFramingAreOneStep) {
  const fs::path copy = tempDir() / "copy.obj";
  fs::copy_file(obj, copy, fs::copy_options::overwrite_existing);
  const Look before = s.doc.look();
  openMesh(s, copy.string());
  sync(s, builder);
  EXPECT_EQ(s.doc.history().undoSteps(), 1u);
  EXPECT_NE(s.scene.parts.source.find("copy.obj"), std::string::npos);
  ASSERT_TRUE(s.doc.undo());
  EXPECT_EQ(s.doc.look(), before);
}

// Opening a mesh imports it on the worker (issue 14: the window never freezes on a mesh): the
// frames meanwhile keep the scene that was built, say which file is loading and ask for it
// once; the import that arrives is built then. The import is held back by the test, so the
// order is forced, not timed.
TEST_F(SceneActions, OpeningAMeshImportsItOnAWorkerWhileTheSceneStays) {
  const fs::path copy = tempDir() / "held.obj";
  fs::copy_file(obj, copy, fs::copy_options::overwrite_existing);
  std::mutex mu;
  std::condition_variable cv;
  bool release = false;
  int loads = 0;
  SceneBuildHooks h = hooksFor(builder);
  h.load = [&](const SceneAssetRequest& r) {
    std::unique_lock<std::mutex> lock(mu);
    ++loads;
    cv.notify_all();
    cv.wait_for(lock, std::chrono::seconds(10), [&] { return release; });  // an inline import fails the checks below
    return loadSceneAsset(r);
  };
  BackgroundJob<LoadedSceneAsset> imports;
  const std::string before = s.scene.parts.source;
  openMesh(s, copy.string());
  syncScene(s, imports, h);
  EXPECT_EQ(s.scene.loadingMesh, fs::absolute(copy).string()) << "the frame did not return while importing";
  EXPECT_EQ(s.scene.parts.source, before) << "the scene changed before its file was imported";
  syncScene(s, imports, h);  // the next frame: still loading, not asked again
  EXPECT_FALSE(s.scene.loadingMesh.empty());
  {
    std::unique_lock<std::mutex> lock(mu);
    cv.wait_for(lock, std::chrono::seconds(10), [&] { return loads > 0; });  // the worker has begun
    release = true;
  }
  cv.notify_all();
  imports.wait();
  EXPECT_EQ(loads, 1) << "the file was asked for twice";
  syncScene(s, imports, h);
  EXPECT_TRUE(s.scene.loadingMesh.empty());
  EXPECT_NE(s.scene.parts.source.find("held.obj"), std::string::npos) << s.scene.parts.source;
  EXPECT_TRUE(builder.hasAsset(sceneAssetRequest(s.doc.look()).key));
  EXPECT_TRUE(s.scene.error.empty()) << s.scene.error;
}

TEST(SceneActionsStart, AMissingMeshOnTheCommandLineLeavesTheDefaults) {
  EditorState s;
  SceneBuilder b;
  startWithMesh(s, (tempDir() / "missing.glb").string());
  try {
    b.build(s.doc.look());
    FAIL() << "a missing mesh builds";
  } catch (const std::exception& e) {
    sceneFailed(s, e.what());
  }
  EXPECT_EQ(s.doc.look(), Look());
  EXPECT_FALSE(s.doc.dirty());
  EXPECT_TRUE(s.messageIsError);
}

TEST(SceneActionsStart, AFailingFirstSceneGoesBackToTheDefaultScene) {
  EditorState s;
  Look l;
  l[P::scene_mesh].path = "nowhere.obj";
  l.setF(P::post_exposure, 1.5f);
  s.doc.reset(l, "p.json");
  sceneFailed(s, "'nowhere.obj': no such file");
  EXPECT_EQ(s.doc.look().path(P::scene_mesh), "");
  EXPECT_EQ(s.doc.look().f(P::post_exposure), 1.5f);  // the rest of the preset stays
  EXPECT_TRUE(s.doc.dirty());                         // and differs from its file
}

TEST(SceneActionsStart, OnlyTheCameraAndLightingLeaveTheSceneAsItIs) {
  Look a, b;
  b.setV3(P::camera_position, glm::vec3(1, 2, 3));
  b.setF(P::post_exposure, 2.0f);
  EXPECT_TRUE(sameSceneInputs(a, b));
  b.setF(P::scene_rotation_y, 10.0f);
  EXPECT_FALSE(sameSceneInputs(a, b));
  Look c;
  c.blendshapes["x"] = 0.5f;
  EXPECT_FALSE(sameSceneInputs(a, c));
  Look d;
  d.baseDir = "/elsewhere";
  EXPECT_FALSE(sameSceneInputs(a, d));
}

TEST(SceneActionsStart, MeshFilesByExtension) {
  EXPECT_TRUE(isMeshFile("a/b/Head.OBJ"));
  EXPECT_TRUE(isMeshFile("x.gltf"));
  EXPECT_TRUE(isMeshFile("x.glb"));
  EXPECT_FALSE(isMeshFile("x.json"));
  EXPECT_FALSE(isMeshFile("x.obj.xz"));
}
