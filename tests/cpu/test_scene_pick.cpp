// Picking a part with a world-space ray (the editor's click-to-select).
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "render/core/scene_pick.h"

namespace eyetooth {
namespace {

// A unit quad in the object's z = 0 plane, facing +z.
std::shared_ptr<const MeshData> quad() {
  auto m = std::make_shared<MeshData>();
  m->positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  m->indices = {0, 1, 2, 0, 2, 3};
  return m;
}

ScenePart part(const std::string& name, glm::mat4 transform) {
  ScenePart p;
  p.name = name;
  p.mesh = quad();
  p.transform = transform;
  return p;
}

// Two quads on the z axis: "near" at z = 2, "far" at z = -3 (scaled x3), a camera at z = 10 looking down -z.
SceneParts twoQuads() {
  SceneParts s;
  s.parts.push_back(part("far", glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -3)), glm::vec3(3.0f))));
  s.parts.push_back(part("near", glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 2))));
  return s;
}

TEST(ScenePick, TheNearerPartWinsWhateverItsOrder) {
  const SceneParts s = twoQuads();
  float t = 0.0f;
  EXPECT_EQ(pickPart(s, {0.2f, 0.3f, 10}, {0, 0, -1}, &t), 1);
  EXPECT_NEAR(t, 8.0f, 1e-5f);  // world distance 10 - 2, although the parts' transforms differ
  const auto hits = pickParts(s, {0.2f, 0.3f, 10}, {0, 0, -1});
  ASSERT_EQ(hits.size(), 2u);
  EXPECT_EQ(hits[0].part, 1);
  EXPECT_EQ(hits[1].part, 0);
  EXPECT_NEAR(hits[1].t, 13.0f, 1e-4f);  // the far quad's scale does not change the world parameter
}

TEST(ScenePick, HiddenPartsAreSkipped) {
  SceneParts s = twoQuads();
  s.parts[1].visible = false;
  float t = 0.0f;
  EXPECT_EQ(pickPart(s, {0.2f, 0.3f, 10}, {0, 0, -1}, &t), 0);
  EXPECT_NEAR(t, 13.0f, 1e-4f);
  s.parts[0].model = ShadingModel::Hidden;
  EXPECT_EQ(pickPart(s, {0.2f, 0.3f, 10}, {0, 0, -1}), -1);
}

TEST(ScenePick, MissesAndRaysPointingAwayHitNothing) {
  const SceneParts s = twoQuads();
  EXPECT_EQ(pickPart(s, {5.0f, 0, 10}, {0, 0, -1}), -1);   // beside both quads (the far one reaches |x| = 3)
  EXPECT_EQ(pickPart(s, {2.0f, 0, 10}, {0, 0, -1}), 0);    // beside the near one, inside the far one
  EXPECT_EQ(pickPart(s, {0.0f, 0, 10}, {0, 0, 1}), -1);    // behind the origin
  EXPECT_EQ(pickPart(s, {0.0f, 0, 0}, {0, 0, 1}), 1);      // between them: only what lies ahead counts
  EXPECT_EQ(pickPart(SceneParts{}, {0, 0, 10}, {0, 0, -1}), -1);
}

TEST(ScenePick, BackFacesAndMirroredTransformsCount) {
  SceneParts s;
  s.parts.push_back(part("mirrored", glm::scale(glm::mat4(1.0f), glm::vec3(-1, 1, 1))));
  EXPECT_EQ(pickPart(s, {0.5f, 0.5f, 5}, {0, 0, -1}), 0);
  EXPECT_EQ(pickPart(s, {0.5f, 0.5f, -5}, {0, 0, 1}), 0);  // from behind
}

}  // namespace
}  // namespace eyetooth
