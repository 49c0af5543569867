// Undo history and the edited document (app/editor/look_history.h,
// document.h): one step per edit, one per gesture, files untouched on error.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/editor/document.h"
#include "render/core/preset.h"
#include "tests/test_files.h"

using namespace eyetooth;
using namespace eyetooth::editor;
namespace fs = std::filesystem;

namespace {
ParamValue floatValue(float x) {
  ParamValue v = paramDesc(P::post_exposure).def;
  v.v.x = x;
  return v;
}
// A folder of this process's own, removed at exit: ctest runs each test as a process of its
// own, two at a time, and a mesh or preset rewritten by one while another reads (maps) it
// fails the reader (once a SIGBUS).
fs::path tempDir() {
  static const eyetooth::testing::TempDir dir("editor-document");
  return dir.dir;
}
}  // namespace

TEST(LookHistory, UndoRedoWalkTheSnapshots) {
  LookHistory h;
  Look a, b, c;
  b.setF(P::post_exposure, 1.0f);
  c.setF(P::post_exposure, 2.0f);
  h.record(a);  // a -> b
  h.record(b);  // b -> c
  Look cur = c;
  EXPECT_TRUE(h.undo(cur));
  EXPECT_EQ(cur, b);
  EXPECT_TRUE(h.undo(cur));
  EXPECT_EQ(cur, a);
  EXPECT_FALSE(h.undo(cur));
  EXPECT_TRUE(h.redo(cur));
  EXPECT_TRUE(h.redo(cur));
  EXPECT_EQ(cur, c);
  EXPECT_FALSE(h.redo(cur));
}

TEST(LookHistory, ANewEditClearsRedoAndTheOldestStepsAreDropped) {
  LookHistory h(3);
  Look l;
  for (int i = 0; i < 5; ++i) h.record(l);
  EXPECT_EQ(h.undoSteps(), 3u);
  h.undo(l);
  EXPECT_TRUE(h.canRedo());
  h.record(l);
  EXPECT_FALSE(h.canRedo());
}

TEST(Document, EachEditIsOneUndoStep) {
  Document d;
  d.applyEdit(P::post_exposure, floatValue(1.0f));
  d.applyEdit(P::post_exposure, floatValue(2.0f));
  EXPECT_EQ(d.history().undoSteps(), 2u);
  EXPECT_TRUE(d.undo());
  EXPECT_FLOAT_EQ(d.look().f(P::post_exposure), 1.0f);
  EXPECT_TRUE(d.redo());
  EXPECT_FLOAT_EQ(d.look().f(P::post_exposure), 2.0f);
}

TEST(Document, AGestureIsOneStepAndAnUneditedOneIsNone) {
  Document d;
  d.beginGesture();  // IsItemActivated
  for (int i = 1; i <= 30; ++i) d.applyEdit(P::post_exposure, floatValue(i * 0.1f));  // a drag, frame by frame
  EXPECT_EQ(d.history().undoSteps(), 0u);
  d.endGesture();  // IsItemDeactivatedAfterEdit
  EXPECT_EQ(d.history().undoSteps(), 1u);
  d.beginGesture();
  d.endGesture();
  EXPECT_EQ(d.history().undoSteps(), 1u);
  d.undo();
  EXPECT_TRUE(d.look().isDefault(P::post_exposure));
}

TEST(Document, SettingTheSameValueRecordsNothing) {
  Document d;
  d.applyEdit(P::post_exposure, d.look()[P::post_exposure]);
  EXPECT_FALSE(d.history().canUndo());
  EXPECT_FALSE(d.dirty());
}

TEST(Document, ResetsAreUndoable) {
  Document d;
  d.applyEdit(P::camera_fov, [] { ParamValue v = paramDesc(P::camera_fov).def; v.v.x = 50; return v; }());
  d.resetGroup("camera");
  EXPECT_TRUE(d.look().isDefault(P::camera_fov));
  d.undo();
  EXPECT_FLOAT_EQ(d.look().f(P::camera_fov), 50.0f);
  d.resetParam(P::camera_fov);
  EXPECT_TRUE(d.look().isDefault(P::camera_fov));
  EXPECT_EQ(d.history().undoSteps(), 2u);
}

TEST(Document, DirtyFollowsTheSavedLookThroughUndo) {
  const fs::path file = tempDir() / "dirty.json";
  Document d;
  d.applyEdit(P::post_exposure, floatValue(1.5f));
  EXPECT_TRUE(d.dirty());
  d.save(file.string());
  EXPECT_FALSE(d.dirty());
  EXPECT_EQ(d.path(), file.string());
  d.undo();
  EXPECT_TRUE(d.dirty());
  d.redo();
  EXPECT_FALSE(d.dirty());
  Look back;
  loadPresetFile(file.string(), back);
  EXPECT_EQ(back, d.look());
}

TEST(Document, ABadPresetLeavesEverythingUntouched) {
  const fs::path good = tempDir() / "good.json", bad = tempDir() / "bad.json";
  Document d;
  d.applyEdit(P::post_exposure, floatValue(1.5f));
  d.save(good.string());
  d.applyEdit(P::post_exposure, floatValue(2.5f));
  std::ofstream(bad) << R"({"camera": {"fov": "wide"}, "post": {"exposur": 1}})";
  const Look before = d.look();
  try {
    d.open(bad.string());
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("camera.fov"), std::string::npos) << msg;
    EXPECT_NE(msg.find("post.exposur"), std::string::npos) << msg;
    EXPECT_NE(msg.find('\n'), std::string::npos) << "one line per problem: " << msg;
  }
  EXPECT_EQ(d.look(), before);
  EXPECT_EQ(d.path(), good.string());
  EXPECT_TRUE(d.dirty());
  EXPECT_EQ(d.history().undoSteps(), 2u);
}

TEST(Document, SaveWithoutAFileNameThrows) {
  Document d;
  EXPECT_THROW(d.save(), std::runtime_error);
}

TEST(Document, AmendChangesTheLastStepWithoutANewOne) {
  Document doc;
  doc.applyEdit(P::post_exposure, floatValue(1.0f));
  Look l = doc.look();
  l.setF(P::camera_fov, 40.0f);
  doc.amend(l);
  EXPECT_EQ(doc.history().undoSteps(), 1u);
  ASSERT_TRUE(doc.undo());
  EXPECT_EQ(doc.look(), Look());  // one undo takes back the edit and its amendment
  Document clean;
  clean.amend(l, true);
  EXPECT_FALSE(clean.dirty());
  clean.amend(Look(), false);
  EXPECT_TRUE(clean.dirty());
}

TEST(Document, AFailedEditIsTakenBackWithoutAStep) {
  Document doc;
  doc.applyEdit(P::post_exposure, floatValue(1.0f));
  const Look good = doc.look();
  ParamValue mesh = doc.look()[P::scene_mesh];
  mesh.path = "missing.obj";
  doc.applyEdit(P::scene_mesh, mesh);
  ASSERT_EQ(doc.history().undoSteps(), 2u);
  doc.revertFailedEdit(good);
  EXPECT_EQ(doc.look(), good);
  EXPECT_EQ(doc.history().undoSteps(), 1u);
  EXPECT_FALSE(doc.history().canRedo());
  // An edit that changed more than the failing part keeps its step, with the rest of it.
  Look both = doc.look();
  both[P::scene_mesh] = mesh;
  both.setF(P::camera_fov, 40.0f);
  doc.applyLook(both);
  Look fixed = both;
  fixed[P::scene_mesh] = good[P::scene_mesh];
  doc.revertFailedEdit(fixed);
  EXPECT_EQ(doc.look(), fixed);
  EXPECT_EQ(doc.history().undoSteps(), 2u);
  ASSERT_TRUE(doc.undo());
  EXPECT_EQ(doc.look(), good);
}

TEST(Document, SaveAsIntoAnotherFolderKeepsRelativePathsPointingAtTheSameFiles) {
  const fs::path a = tempDir() / "rebase-a", b = tempDir() / "rebase-b" / "deeper";
  fs::create_directories(a / "maps");
  fs::create_directories(b);
  std::ofstream(a / "look.json") << R"({"env": {"path": "maps/studio.exr"}, "parts": {"skin": {"textures": {"albedo": "maps/skin.png"}}}})";
  Document d;
  d.open((a / "look.json").string());
  const std::string env = resolveLookPath(d.look(), d.look()[P::env_path].path);
  const std::string tex = resolveLookPath(d.look(), d.look().parts.at("skin").textures.at("albedo"));
  EXPECT_EQ(fs::path(env).lexically_normal(), (a / "maps/studio.exr").lexically_normal());
  d.save((b / "copy.json").string());
  EXPECT_FALSE(d.dirty());
  EXPECT_EQ(fs::path(resolveLookPath(d.look(), d.look()[P::env_path].path)).lexically_normal(), fs::path(env).lexically_normal());
  Look reloaded;
  loadPresetFile((b / "copy.json").string(), reloaded);
  EXPECT_EQ(reloaded[P::env_path].path, "../../rebase-a/maps/studio.exr") << "relative stays relative";
  EXPECT_EQ(fs::path(resolveLookPath(reloaded, reloaded[P::env_path].path)).lexically_normal(),
            fs::path(env).lexically_normal());
  EXPECT_EQ(fs::path(resolveLookPath(reloaded, reloaded.parts.at("skin").textures.at("albedo"))).lexically_normal(),
            fs::path(tex).lexically_normal());
}
