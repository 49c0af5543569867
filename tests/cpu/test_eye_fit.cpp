// Eye fitting (render/core/eye_fit.h): generated eyeballs placed and rotated at random
// (fixed seed) are recovered with and without a separate cornea shell and an iris disc;
// the shipped ICT-FaceKit eyes fit where their meshes say.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <chrono>
#include <map>
#include <random>
#include <set>

#include "render/core/eye_fit.h"
#include "render/core/eye_model.h"
#include "render/core/mesh_import.h"
#include "render/core/scene_parts.h"
#include "shaders/common_constants.h"

namespace eyetooth {
namespace {

MeshData transformed(const MeshData& m, const glm::dmat4& pose) {
  MeshData out = m;
  for (auto& p : out.positions) p = glm::vec3(pose * glm::dvec4(glm::dvec3(p), 1.0));
  return out;
}

// The corneal cap of the generated eyeball alone (limbus ring included): a cornea shell.
MeshData corneaShell(const EyeGeometry& g, int segments, int corneaRings) {
  const MeshData eye = makeEyeballMesh(g, segments, 4, corneaRings);
  MeshData out;
  std::map<uint32_t, uint32_t> remap;
  const float zl = float(g.limbusZ()) - 1e-4f;
  for (uint32_t i = 0; i < eye.positions.size(); ++i)
    if (eye.positions[i].z >= zl) {
      remap[i] = uint32_t(out.positions.size());
      out.positions.push_back(eye.positions[i]);
    }
  for (size_t t = 0; t + 2 < eye.indices.size(); t += 3)
    if (remap.count(eye.indices[t]) && remap.count(eye.indices[t + 1]) && remap.count(eye.indices[t + 2]))
      for (int k = 0; k < 3; ++k) out.indices.push_back(remap[eye.indices[t + k]]);
  return out;
}

// A flat iris disc at the iris plane, out to the limbus.
MeshData irisDisc(const EyeGeometry& g, int segments, int rings) {
  MeshData m;
  m.positions.push_back(glm::vec3(0, 0, float(g.irisZ())));
  for (int r = 1; r <= rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const double a = 2.0 * ET_PI * s / segments, rho = g.limbusRadius * r / rings;
      m.positions.push_back(glm::vec3(float(rho * std::cos(a)), float(rho * std::sin(a)), float(g.irisZ())));
    }
  for (int s = 0; s < segments; ++s) m.indices.insert(m.indices.end(), {0u, uint32_t(1 + s), uint32_t(1 + (s + 1) % segments)});
  for (int r = 1; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const uint32_t a = uint32_t(1 + (r - 1) * segments + s), b = uint32_t(1 + (r - 1) * segments + (s + 1) % segments);
      m.indices.insert(m.indices.end(), {a, a + uint32_t(segments), b, b, a + uint32_t(segments), b + uint32_t(segments)});
    }
  return m;
}

double degreesBetween(const glm::dvec3& a, const glm::dvec3& b) {
  return glm::degrees(std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0)));
}

struct Worst {
  double centre = 0, radius = 0, gaze = 0, limbus = 0, limbusZ = 0, apex = 0, iris = 0, corneaR = 0;
};

// Several random poses (seed 11): the fit in the pose's frame against the generator's numbers.
// Tolerances: the 0.05 mm and 0.5°; the limbus, apex and iris plane sit on mesh vertices
// (the limbus ring, the apex vertex, the disc), so they are held to 0.05 mm too.
Worst checkPoses(bool shell, bool disc, int segments, int scleraRings, int corneaRings) {
  EyeGeometry g;
  g.scleraRadius = 11.7;
  g.limbusRadius = 5.8;
  g.irisDepth = 2.6;
  const MeshData bulged = makeEyeballMesh(g, segments, scleraRings, corneaRings);
  const MeshData sphere = makeUvSphere(float(g.scleraRadius), segments, scleraRings);  // poles off the axis
  const MeshData cap = corneaShell(g, segments, corneaRings);
  const MeshData iris = irisDisc(g, segments, 12);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Worst w;
  for (int pose = 0; pose < 6; ++pose) {
    const glm::dvec3 at(40.0 * u(rng), 40.0 * u(rng), 80.0 + 40.0 * u(rng));
    const glm::dvec3 rotAxis = glm::normalize(glm::dvec3(u(rng), u(rng), u(rng)));
    const glm::dmat4 m = glm::rotate(glm::translate(glm::dmat4(1.0), at), glm::radians(180.0 * u(rng)), rotAxis);
    // The sphere part has its own random orientation within the eye: its poles tell nothing.
    const glm::dmat4 sphereTurn = glm::rotate(glm::dmat4(1.0), 1.1, glm::normalize(glm::dvec3(0.4, 1.0, 0.3)));
    const MeshData scl = shell ? transformed(sphere, m * sphereTurn) : transformed(bulged, m);
    const MeshData cor = transformed(cap, m), iri = transformed(iris, m);
    EyeFitInput in;
    in.sclera = &scl;
    if (shell) in.corneas.push_back(&cor);
    if (disc) in.irises.push_back(&iri);
    const auto f = fitEye(in);
    EXPECT_TRUE(f) << "pose " << pose;
    if (!f) continue;
    const glm::dvec3 gaze = glm::normalize(glm::dvec3(m * glm::dvec4(0, 0, 1, 0)));
    const std::string where = "pose " + std::to_string(pose) + (shell ? " shell" : " bulge") + (disc ? " disc" : "");
    w.centre = std::max(w.centre, glm::length(f->centre - at));
    w.radius = std::max(w.radius, std::abs(f->radius - g.scleraRadius));
    w.gaze = std::max(w.gaze, degreesBetween(f->axis, gaze));
    w.limbus = std::max(w.limbus, std::abs(f->limbusRadius - g.limbusRadius));
    w.limbusZ = std::max(w.limbusZ, std::abs(f->limbusZ - g.limbusZ()));
    w.apex = std::max(w.apex, std::abs(f->apexZ - g.apexZ()));
    if (disc) w.iris = std::max(w.iris, std::abs(f->irisZ - g.irisZ()));
    else EXPECT_TRUE(std::isnan(f->irisZ)) << where << ": no iris part, no iris plane";
    const EyeGeometry fg = eyeGeometryFromFit(*f, g);
    w.corneaR = std::max(w.corneaR, std::abs(fg.corneaApexRadius - g.corneaApexRadius));
    EXPECT_NEAR(glm::length(f->centre - at), 0.0, 0.05) << where;
    EXPECT_NEAR(f->radius, g.scleraRadius, 0.05) << where;
    EXPECT_LT(degreesBetween(f->axis, gaze), 0.5) << where;
    EXPECT_NEAR(f->limbusRadius, g.limbusRadius, 0.05) << where;
    EXPECT_NEAR(f->limbusZ, g.limbusZ(), 0.05) << where;
    EXPECT_NEAR(f->apexZ, g.apexZ(), 0.05) << where;
    if (disc) {
      EXPECT_NEAR(f->irisZ, g.irisZ(), 0.05) << where;
    }
    // The model on the fit is the generator's eye: the same cap through the same apex.
    EXPECT_NEAR(fg.corneaApexRadius, g.corneaApexRadius, 0.1) << where;
    EXPECT_NEAR(fg.apexZ(), g.apexZ(), 0.05) << where;
    EXPECT_NEAR(fg.irisZ(), disc ? g.irisZ() : fg.apexZ() - g.irisDepth, 0.05) << where;
  }
  std::printf("eye fit %s%s %d/%d/%d: worst centre %.2e mm, radius %.2e mm, gaze %.3f deg, limbus %.2e mm, "
              "limbus z %.2e mm, apex %.2e mm, iris %.2e mm, cornea R %.2e mm\n",
              shell ? "shell" : "bulge", disc ? "+disc" : "", segments, scleraRings, corneaRings, w.centre, w.radius,
              w.gaze, w.limbus, w.limbusZ, w.apex, w.iris, w.corneaR);
  return w;
}

TEST(EyeFit, RecoversAGeneratedEyeballWithItsCornealBulge) {
  checkPoses(false, false, 128, 64, 32);
  checkPoses(false, false, 48, 24, 8);   // coarse: the bulge is a few rings
  checkPoses(false, false, 64, 16, 48);  // the cornea holds most of the vertices
}

TEST(EyeFit, RecoversAGeneratedEyeballWithASeparateCorneaShell) {
  checkPoses(true, false, 128, 64, 32);
  checkPoses(true, false, 48, 24, 8);
}

TEST(EyeFit, TheIrisDiscGivesTheIrisPlane) {
  checkPoses(false, true, 96, 48, 24);
  checkPoses(true, true, 96, 48, 24);
}

TEST(EyeFit, FailsCleanlyOnTooLittle) {
  EXPECT_FALSE(fitEye({}));
  MeshData few;
  few.positions = {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}};
  EyeFitInput in;
  in.sclera = &few;
  EXPECT_FALSE(fitEye(in));
}

// The shipped head: both eyes fitted from their sclera and iris parts, mirror images of each
// other, the axis within 1.5° of each eyeball's axis of revolution (the line through the two
// vertices where all 32 segments of its rings meet), the limbus on the iris disc.
TEST(EyeFit, IctHeadEyesFollowTheirMeshes) {
  const ImportedAsset a = importMesh(defaultHeadPath());
  std::map<std::string, const MeshData*> part;
  for (const auto& p : a.parts) part[p.name] = &p.mesh;
  std::optional<EyeFit> fits[2];
  const char* sclera[2] = {"M_ScleraRight", "M_ScleraLeft"};
  const char* iris[2] = {"M_IrisRight", "M_IrisLeft"};
  for (int k = 0; k < 2; ++k) {
    ASSERT_TRUE(part.count(sclera[k]) && part.count(iris[k]));
    EyeFitInput in;
    in.sclera = part[sclera[k]];
    in.irises = {part[iris[k]]};
    const auto t0 = std::chrono::steady_clock::now();
    fits[k] = fitEye(in);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_TRUE(fits[k]);
    const EyeFit& f = *fits[k];
    // The poles: positions with the most distinct neighbours.
    const MeshData& m = *part[sclera[k]];
    std::map<std::tuple<float, float, float>, std::set<std::tuple<float, float, float>>> nb;
    auto key = [&](uint32_t i) { return std::make_tuple(m.positions[i].x, m.positions[i].y, m.positions[i].z); };
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3)
      for (int j = 0; j < 3; ++j) nb[key(m.indices[t + j])].insert(key(m.indices[t + (j + 1) % 3]));
    std::vector<glm::dvec3> poles;
    for (const auto& [p, n] : nb)
      if (n.size() >= 16) poles.push_back(glm::dvec3(std::get<0>(p), std::get<1>(p), std::get<2>(p)));
    ASSERT_EQ(poles.size(), 2u);
    glm::dvec3 poleAxis = poles[0] - poles[1];
    if (glm::dot(poleAxis, f.axis) < 0) poleAxis = -poleAxis;
    const double off = degreesBetween(f.axis, poleAxis);
    std::printf("ICT %s (%.1f ms): centre (%.2f, %.2f, %.2f) r %.3f rms %.3f mm; axis %.2f deg from the pole axis (%s); "
                "limbus r %.2f z %.2f (%s), iris z %.2f, apex z %.2f, rim r %.2f mm\n",
                sclera[k], ms, f.centre.x, f.centre.y, f.centre.z, f.radius, f.rms, off, f.axisFrom.c_str(),
                f.limbusRadius, f.limbusZ, f.limbusFrom.c_str(), f.irisZ, f.apexZ, f.ringRadius);
    EXPECT_LT(off, 1.5);
    EXPECT_GT(f.radius, 14.0);
    EXPECT_LT(f.radius, 17.0);
    EXPECT_EQ(f.limbusFrom, "iris disc");
    EXPECT_GT(f.limbusRadius, 4.5);
    EXPECT_LT(f.limbusRadius, 7.0);
    EXPECT_LE(f.irisZ, f.limbusZ);
    EXPECT_GT(f.apexZ, f.limbusZ + 1.0);
    EXPECT_LT(f.apexZ, f.limbusZ + 3.0);
  }
  EXPECT_NEAR(fits[0]->centre.x, -fits[1]->centre.x, 0.05);
  EXPECT_NEAR(fits[0]->centre.y, fits[1]->centre.y, 0.05);
  EXPECT_NEAR(fits[0]->axis.x, -fits[1]->axis.x, 1e-3);
  EXPECT_NEAR(fits[0]->limbusRadius, fits[1]->limbusRadius, 0.05);
}

}  // namespace
}  // namespace eyetooth
