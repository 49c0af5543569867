// Action scripts (app/editor/script.h) run without a window: parsing, and
// actions going through Document so that undo sees them.
#include <gtest/gtest.h>

#include <cmath>

#include "app/editor/camera_controls.h"
#include "app/editor/editor_state.h"
#include "app/editor/script.h"
#include "render/core/camera.h"

using namespace eyetooth;
using namespace eyetooth::editor;

namespace {
// The camera these tests start from, independent of the table's defaults.
Look cameraLook() {
  Look l;
  l.setV3(P::camera_position, glm::vec3(0, 0, 4));
  l.setV3(P::camera_target, glm::vec3(0));
  l.setF(P::camera_fov, 30.0f);
  return l;
}

std::string runAll(EditorState& s, const std::string& text) {
  std::vector<ScriptAction> actions;
  if (auto e = parseScript(text, "t.txt", actions); !e.empty()) return e;
  for (const auto& a : actions) {
    int wait = 0;
    std::string err;
    if (runScriptAction(s, a, wait, err) == ScriptStep::Failed) return std::to_string(a.line) + ": " + err;
  }
  return "";
}
}  // namespace

TEST(Script, ParsesActionsCommentsAndBlankLines) {
  std::vector<ScriptAction> a;
  ASSERT_EQ(parseScript("# comment\n\nset surface.diffuse_albedo 0.5, 0.4, 0.3  # trailing\nquit\n", "t", a), "");
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0].line, 3);
  EXPECT_EQ(a[0].verb, "set");
  EXPECT_EQ(a[0].rest, "surface.diffuse_albedo 0.5, 0.4, 0.3");
  EXPECT_EQ(a[1].verb, "quit");
}

TEST(Script, ReportsTheFirstBadLine) {
  std::vector<ScriptAction> a;
  EXPECT_EQ(parseScript("undo\nfly away\n", "s.txt", a), "s.txt:2: unknown action 'fly'");
  a.clear();
  EXPECT_EQ(parseScript("undo 3\n", "s.txt", a), "s.txt:1: wrong number of arguments for 'undo'");
  a.clear();
  EXPECT_EQ(parseScript("set post.exposure\n", "s.txt", a), "s.txt:1: wrong number of arguments for 'set'");
}

TEST(Script, SetUndoRedoExpect) {
  EditorState s;
  EXPECT_EQ(runAll(s, "set post.exposure 1.5\nset post.tonemap none\nexpect-undo 2\nundo\n"
                      "expect post.tonemap filmic\nexpect post.exposure 1.5\nredo\nexpect post.tonemap none\n"),
            "");
  EXPECT_NE(runAll(s, "expect post.exposure 3"), "");
  EXPECT_NE(runAll(s, "set post.exposure 99").find("out of range"), std::string::npos);
  EXPECT_NE(runAll(s, "set post.exposur 1").find("did you mean 'post.exposure'"), std::string::npos);
}

TEST(Script, CameraActionsAreUndoableEdits) {
  EditorState s;
  EXPECT_EQ(runAll(s, "orbit 100 0\nzoom 3\nfocal 50\nexpect-undo 3\n"), "");
  EXPECT_NEAR(s.doc.look().f(P::camera_fov), fovFromFocalLength(50.0f), 1e-4f);
  EXPECT_EQ(runAll(s, "undo\nundo\nundo\n"), "");
  EXPECT_EQ(s.doc.look(), Look());
}

TEST(Script, CompareActions) {
  EditorState s;
  EXPECT_NE(runAll(s, "view split"), "") << "no B yet";
  EXPECT_EQ(runAll(s, "snapshot-b\nset post.exposure 1\nview diff\nsplit 0.25\n"), "");
  EXPECT_TRUE(s.compare.hasB);
  EXPECT_EQ(s.compare.mode, ViewMode::Difference);
  EXPECT_FLOAT_EQ(s.compare.split, 0.25f);
  EXPECT_TRUE(s.compare.b.isDefault(P::post_exposure)) << "B is the look before the edit";
}

TEST(CameraControls, OrbitKeepsTheDistanceToTheTargetAndTheUpVector) {
  Look l = cameraLook();
  const float d0 = glm::length(l.v3(P::camera_position) - l.v3(P::camera_target));
  orbitCamera(l, 360.0f, 0.0f);  // 90 degrees of yaw at 0.25 deg/pixel
  const glm::vec3 p = l.v3(P::camera_position);
  EXPECT_NEAR(glm::length(p - l.v3(P::camera_target)), d0, 1e-4f);
  EXPECT_NEAR(std::abs(p.x), d0, 1e-3f);
  EXPECT_NEAR(p.y, 0.0f, 1e-4f);
  orbitCamera(l, 0.0f, 10000.0f);  // far past the pole: clamped to 89 degrees
  const glm::vec3 q = l.v3(P::camera_position) - l.v3(P::camera_target);
  EXPECT_NEAR(std::asin(q.y / glm::length(q)), glm::radians(89.0f), 1e-3f);
}

TEST(CameraControls, PanMovesPositionAndTargetTogether) {
  Look l = cameraLook();
  const glm::vec3 off = l.v3(P::camera_position) - l.v3(P::camera_target);
  panCamera(l, 100.0f, 0.0f, 720.0f);
  EXPECT_NEAR(glm::length(l.v3(P::camera_position) - l.v3(P::camera_target) - off), 0.0f, 1e-5f);
  // Dragging right moves the camera left (-x) so the scene follows the cursor.
  EXPECT_LT(l.v3(P::camera_target).x, 0.0f);
  // 720 pixels = the full view height at the target's distance.
  Look m = cameraLook();
  panCamera(m, 0.0f, 720.0f, 720.0f);
  const float h = 2.0f * glm::length(off) * std::tan(glm::radians(m.f(P::camera_fov)) * 0.5f);
  EXPECT_NEAR(m.v3(P::camera_target).y, h, 1e-3f);
}

TEST(CameraControls, ZoomScalesTheDistanceAndNeverReachesTheTarget) {
  Look l = cameraLook();
  zoomCamera(l, 1.0f);
  EXPECT_NEAR(glm::length(l.v3(P::camera_position)), 4.0f * 0.9f, 1e-5f);
  zoomCamera(l, 10000.0f);
  EXPECT_GT(glm::length(l.v3(P::camera_position) - l.v3(P::camera_target)), 0.0f);
}
