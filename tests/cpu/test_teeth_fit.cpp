// Teeth fitting (render/core/teeth_fit.h): the generated dentition is split into its 28 teeth
// and two arches exactly as it was made, with per-arch cylinders near the generator's own fit;
// the ICT-FaceKit teeth (one mesh, both arches) split into 16 upper and 16 lower teeth.
#include <gtest/gtest.h>

#include <chrono>
#include <map>

#include "render/core/mesh_import.h"
#include "render/core/scene_parts.h"
#include "render/core/teeth_fit.h"

namespace eyetooth {
namespace {

double degreesBetween(const glm::dvec3& a, const glm::dvec3& b) {
  return glm::degrees(std::acos(std::clamp(std::abs(glm::dot(glm::normalize(a), glm::normalize(b))), 0.0, 1.0)));
}

// Distance between the cylinders' axes at height y (where the crowns are).
double axisOffsetAt(const Cylinder& a, const Cylinder& b, double y) {
  auto at = [&](const Cylinder& c) { return c.point + c.axis * ((y - c.point.y) / c.axis.y); };
  const glm::dvec3 d = at(a) - at(b);
  return glm::length(glm::dvec2(d.x, d.z));
}

TEST(TeethFit, SplitsTheGeneratedDentitionIntoItsTeethAndArches) {
  const Dentition d = makeDentition(DentitionParams{});
  const DentitionFit f = fitDentition({&d.teeth}, {&d.gums});
  EXPECT_TRUE(f.byComponents);
  EXPECT_EQ(f.teeth[0], 14);
  EXPECT_EQ(f.teeth[1], 14);
  ASSERT_EQ(f.uvs.size(), 1u);
  ASSERT_EQ(f.uvs[0].size(), d.teeth.uvs.size());
  size_t wrongArch = 0;
  double hErr = 0.0;
  size_t hN = 0;
  for (size_t i = 0; i < d.teeth.uvs.size(); ++i) {
    wrongArch += (f.uvs[0][i].x < 0.5f) != (d.teeth.uvs[i].x < 0.5f);
    // Over the crowns the gums leave visible (the generator's coordinate starts 2 mm inside them).
    if (d.teeth.uvs[i].y > 0.25f) hErr += std::abs(f.uvs[0][i].y - d.teeth.uvs[i].y), ++hN;
  }
  EXPECT_EQ(wrongArch, 0u);
  const double meanHErr = hErr / double(std::max<size_t>(hN, 1));
  EXPECT_LT(meanHErr, 0.08);
  EXPECT_GT(f.occlusal, -2.0);  // the generator's occlusal plane is y = 0, the edges overlap by 2.5 mm
  EXPECT_LT(f.occlusal, 2.0);
  for (int a = 0; a < 2; ++a) {
    const Cylinder& got = f.cylinders[a];
    const Cylinder& want = d.cylinders[a];
    const double radiusErr = std::abs(got.radius - want.radius), tilt = degreesBetween(got.axis, want.axis);
    const double offset = axisOffsetAt(got, want, a == 0 ? 4.0 : -4.0);
    std::printf("teeth fit, generated arch %d: radius %.2f vs %.2f mm, axis %.2f deg, axis offset %.2f mm; "
                "mean crown height error %.3f\n", a, got.radius, want.radius, tilt, offset, meanHErr);
    // The generator fits the labial faces of incisors to premolars it knows; the fit finds them by
    // their normals, so it takes a few more and fewer points near the contacts.
    EXPECT_LT(radiusErr, 2.0) << "arch " << a;
    EXPECT_LT(tilt, 5.0) << "arch " << a;
    EXPECT_LT(offset, 2.0) << "arch " << a;
  }
}

TEST(TeethFit, IctTeethSplitIntoUpperAndLowerArches) {
  const ImportedAsset a = importMesh(defaultHeadPath());
  const MeshData *teeth = nullptr, *gums = nullptr;
  for (const auto& p : a.parts) {
    if (p.name == "M_Teeth") teeth = &p.mesh;
    if (p.name == "M_GumsTongue") gums = &p.mesh;
  }
  ASSERT_TRUE(teeth && gums);
  const auto t0 = std::chrono::steady_clock::now();
  const DentitionFit f = fitDentition({teeth}, {gums});
  std::printf("teeth fit, ICT: %.1f ms\n",
              std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  EXPECT_TRUE(f.byComponents);
  EXPECT_EQ(f.teeth[0], 16);
  EXPECT_EQ(f.teeth[1], 16);
  // Every upper vertex's tooth lies above every lower one's: compare centroids per tooth (uv.x).
  std::map<float, std::pair<double, int>> toothY;
  for (size_t i = 0; i < teeth->positions.size(); ++i) {
    auto& t = toothY[f.uvs[0][i].x];
    t.first += teeth->positions[i].y, ++t.second;
  }
  ASSERT_EQ(toothY.size(), 32u);
  double lowestUpper = 1e9, highestLower = -1e9;
  for (const auto& [x, t] : toothY) {
    const double y = t.first / t.second;
    if (x < 0.5f) lowestUpper = std::min(lowestUpper, y);
    else highestLower = std::max(highestLower, y);
  }
  EXPECT_GT(lowestUpper, highestLower);
  EXPECT_GT(f.gumLine[0], f.occlusal);
  EXPECT_LT(f.gumLine[1], f.occlusal);
  for (int k = 0; k < 2; ++k) {
    std::printf("teeth fit, ICT arch %d: %d teeth, cylinder radius %.2f mm, axis (%.3f, %.3f, %.3f), crown %.2f mm, "
                "gum line y %.2f, occlusal y %.2f\n", k, f.teeth[k], f.cylinders[k].radius, f.cylinders[k].axis.x,
                f.cylinders[k].axis.y, f.cylinders[k].axis.z, f.crownLength[k], f.gumLine[k], f.occlusal);
    EXPECT_GT(f.cylinders[k].radius, 15.0);
    EXPECT_LT(f.cylinders[k].radius, 45.0);
    // The ICT incisors are proclined: the labial faces lean, and their cylinders with them
    // (measured 30° upper, 24° lower, tilting the front normals down and up respectively).
    EXPECT_LT(degreesBetween(f.cylinders[k].axis, glm::dvec3(0, 1, 0)), 40.0);
    const double lean = glm::dot(f.cylinders[k].axis, glm::dvec3(0, 0, 1));
    EXPECT_TRUE(k == 0 ? lean > 0.0 : lean < 0.0) << "arch " << k << ": the front normal faces " << (k == 0 ? "down" : "up");
    EXPECT_GT(f.crownLength[k], 5.0);  // visible crowns of a 1.2× scaled head: 8-13 mm at the incisors
    EXPECT_LT(f.crownLength[k], 14.0);
  }
}

}  // namespace
}  // namespace eyetooth
