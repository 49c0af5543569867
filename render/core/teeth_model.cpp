#include "render/core/teeth_model.h"

#include <algorithm>
#include <cmath>

#include "render/core/noise.h"
#include "render/core/params.h"
#include "shaders/common_constants.h"

namespace eyetooth {

DentitionParams dentitionFromLook(const Look& look) {
  DentitionParams p;
  p.archWidth = look.f(P::teeth_arch_width);
  p.archDepth = look.f(P::teeth_arch_depth);
  p.archShape = look.f(P::teeth_arch_shape);
  p.variation = look.f(P::teeth_variation);
  p.wear = look.f(P::teeth_wear);
  p.seed = uint32_t(look.i(P::teeth_seed));
  return p;
}

glm::dvec3 Cylinder::normalAt(const glm::dvec3& p) const {
  const glm::dvec3 d = p - point;
  const glm::dvec3 radial = d - glm::dot(d, axis) * axis;
  const double l = glm::length(radial);
  return l > 1e-12 ? radial / l : glm::dvec3(0, 0, 1);
}


namespace {

constexpr double kPi = ET_PI;

struct ToothSize { double length, width, depth; };  // crown length, mesiodistal, labiolingual (ANATOMY.md)

ToothSize toothSize(ToothType t, bool upper) {
  static const ToothSize up[] = {{10.5, 8.5, 7.0}, {9.0, 6.5, 6.0}, {10.0, 7.5, 8.0}, {8.5, 7.0, 9.0},
                                 {8.5, 7.0, 9.0},  {7.5, 10.0, 11.0}, {7.0, 9.0, 11.0}};
  static const ToothSize lo[] = {{9.0, 5.0, 6.0}, {9.5, 5.5, 6.5}, {11.0, 7.0, 7.5}, {8.5, 7.0, 7.5},
                                 {8.0, 7.0, 8.0}, {7.5, 11.0, 10.5}, {7.0, 10.5, 10.0}};
  return (upper ? up : lo)[int(t)];
}

double smoothstep(double a, double b, double x) {
  const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

// Half-extents of the crown cross-section at normalized height h (0 cervical, 1 incisal/occlusal).
void crossSection(ToothType t, double h, const ToothSize& s, double& a, double& b) {
  const double bulge = 0.78 + 0.22 * std::sin(kPi * 0.5 * std::min(1.0, h * 1.7));
  // 0.92: neighbours touch only at their contact points, leaving embrasures (gaps) near the gum and edge
  a = 0.5 * s.width * bulge * 0.92;
  b = 0.5 * s.depth * bulge;
  switch (t) {
    case ToothType::CentralIncisor:
    case ToothType::LateralIncisor:
      b *= 1.0 - 0.8 * std::pow(h, 1.6);   // thin incisal edge
      a *= 1.0 + 0.06 * h;                  // slightly wider at the edge
      break;
    case ToothType::Canine:
      a *= 1.0 - 0.45 * smoothstep(0.55, 1.0, h);
      b *= 1.0 - 0.55 * std::pow(h, 1.8);
      break;
    default:
      break;  // premolars and molars keep a full occlusal table
  }
}

// Height of the occlusal/incisal surface above the crown length at (u, v) in [-1,1]²
// across the section (u mesiodistal, v labiolingual), in mm.
double occlusalRelief(ToothType t, double u, double v, const ToothSize& s, double wear) {
  auto bump = [](double u, double v, double cu, double cv, double r) {
    return std::exp(-((u - cu) * (u - cu) + (v - cv) * (v - cv)) / (r * r));
  };
  double h = 0.0;
  switch (t) {
    case ToothType::CentralIncisor:
    case ToothType::LateralIncisor:
      h = -0.5 * u * u - 1.4 * std::pow(u * u, 4.0);  // rounded incisal corners
      break;
    case ToothType::Canine:
      h = 1.2 * (1.0 - std::min(1.0, std::abs(u))) - 0.8;  // a single pointed cusp
      break;
    case ToothType::FirstPremolar:
    case ToothType::SecondPremolar:
      h = 1.4 * (bump(u, v, 0, 0.45, 0.45) + 0.8 * bump(u, v, 0, -0.45, 0.45)) - 1.0;  // buccal + lingual cusp
      break;
    default:
      h = 1.3 * (bump(u, v, -0.45, 0.45, 0.4) + bump(u, v, 0.45, 0.45, 0.4) + bump(u, v, -0.45, -0.45, 0.4) +
                 bump(u, v, 0.45, -0.45, 0.4)) - 1.1;  // four cusps around a central fossa
      break;
  }
  return h * (1.0 - wear) * std::min(1.0, s.length / 8.0);
}

struct ArchFrame {
  glm::dvec3 origin;     // the tooth's cervical centre
  glm::dvec3 tangent;    // along the arch (mesiodistal, away from the midline)
  glm::dvec3 outward;    // labial/buccal
  glm::dvec3 up;         // crown axis towards the occlusal plane
};

// Point on the arch curve z = depth·(1 − |x/hw|^shape) at arc length s from the midline (x ≥ 0 side).
void archPoint(double s, double hw, double depth, double shape, double& x, double& z, double& tx, double& tz) {
  x = 0.0;
  const double ds = 0.05;
  double travelled = 0.0;
  auto zf = [&](double xx) { return depth * (1.0 - std::pow(std::min(std::abs(xx) / hw, 1.0), shape)); };
  while (travelled < s && x < hw) {
    const double nx = x + ds;
    travelled += std::hypot(ds, zf(nx) - zf(x));
    x = nx;
  }
  z = zf(x);
  const double dz = (zf(x + 1e-3) - zf(x - 1e-3)) / 2e-3;
  const double l = std::hypot(1.0, dz);
  tx = 1.0 / l;
  tz = dz / l;
}

// uv.x: tooth index / 28 (per-tooth colour variation), uv.y: height along the crown,
// 0 at the cervical line, 1 at the incisal edge (enamel/dentin blend, edge translucency).
void appendTooth(MeshData& m, ToothType type, const ToothSize& s, const ArchFrame& f, double wear,
                 std::vector<glm::dvec3>* labialPoints, int toothIndex) {
  const int ns = 40, nr = 14, nl = 6;
  const uint32_t base = uint32_t(m.positions.size());
  auto emit = [&](const glm::dvec3& local, const glm::dvec3& nLocal) {
    const glm::dvec3 p = f.origin + local.x * f.tangent + local.y * f.up + local.z * f.outward;
    const glm::dvec3 n = glm::normalize(nLocal.x * f.tangent + nLocal.y * f.up + nLocal.z * f.outward);
    m.positions.push_back(glm::vec3(p));
    m.normals.push_back(glm::vec3(n));
    m.uvs.push_back({float(toothIndex) / 28.0f, float(std::clamp((local.y + 2.0) / (s.length + 2.0), 0.0, 1.0))});
    m.tangents.push_back(glm::vec4(glm::vec3(f.tangent), 1));
    return p;
  };
  // Side walls: superellipse sections (exponent 2.6) from the cervical line (h = 0, 2 mm inside the gum) to the edge.
  const double n = 2.6;
  auto sectionPoint = [&](double h, double phi, double& x, double& z) {
    double a, b;
    crossSection(type, h, s, a, b);
    const double c = std::cos(phi), sn = std::sin(phi);
    x = a * (c < 0 ? -1 : 1) * std::pow(std::abs(c), 2.0 / n);
    z = b * (sn < 0 ? -1 : 1) * std::pow(std::abs(sn), 2.0 / n);
  };
  auto topHeight = [&](double x, double z) {
    double a, b;
    crossSection(type, 1.0, s, a, b);
    return s.length + occlusalRelief(type, x / std::max(a, 1e-3), z / std::max(b, 1e-3), s, wear);
  };
  // Vertices on a (ring, segment) grid; normals by finite differences of the parametric surface.
  auto wall = [&](double h, double phi) {
    double x, z;
    sectionPoint(h, phi, x, z);
    double y = -2.0 + (s.length + 2.0) * h;
    if (h >= 1.0) y = topHeight(x, z);
    // incisors and canines lean labially towards the edge
    const double lean = (type <= ToothType::Canine ? 0.12 : 0.04) * (y + 2.0);
    return glm::dvec3(x, y, z + lean);
  };
  auto lid = [&](double r, double phi) {
    double x, z;
    sectionPoint(1.0, phi, x, z);
    x *= r;
    z *= r;
    const double lean = (type <= ToothType::Canine ? 0.12 : 0.04) * (s.length + 2.0);
    return glm::dvec3(x, topHeight(x, z), z + lean);
  };
  std::vector<std::vector<glm::dvec3>> grid;  // rows: wall rings (h up) then lid rings (r down to 0)
  for (int r = 0; r <= nr; ++r) {
    std::vector<glm::dvec3> row;
    for (int i = 0; i < ns; ++i) row.push_back(wall(double(r) / nr, 2 * kPi * i / ns));
    grid.push_back(row);
  }
  for (int r = nl - 1; r >= 0; --r) {
    std::vector<glm::dvec3> row;
    for (int i = 0; i < ns; ++i) row.push_back(lid(double(r) / nl, 2 * kPi * i / ns));
    grid.push_back(row);
  }
  const int rows = int(grid.size());
  for (int r = 0; r < rows; ++r)
    for (int i = 0; i < ns; ++i) {
      const glm::dvec3& p = grid[r][i];
      const glm::dvec3 du = grid[r][(i + 1) % ns] - grid[r][(i + ns - 1) % ns];
      const glm::dvec3 dv = grid[std::min(r + 1, rows - 1)][i] - grid[std::max(r - 1, 0)][i];
      glm::dvec3 nn = glm::cross(dv, du);  // outward: phi turns x towards z, rows climb the wall then close the lid
      if (glm::length(nn) < 1e-9) nn = glm::dvec3(0, 1, 0);  // the lid centre
      nn = glm::normalize(nn);
      if (r == rows - 1) nn = glm::dvec3(0, 1, 0);
      const glm::dvec3 world = emit(p, nn);
      // labial/buccal crown surface (the part an observer sees) for the cylinder fit
      if (labialPoints && r > 2 && r < nr && std::sin(2 * kPi * i / ns) > 0.5) labialPoints->push_back(world);
    }
  for (int r = 0; r + 1 < rows; ++r)
    for (int i = 0; i < ns; ++i) {
      const uint32_t a = base + r * ns + i, b = base + r * ns + (i + 1) % ns;
      const uint32_t c = a + ns, d = b + ns;
      m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
    }
}

}  // namespace

Dentition makeDentition(const DentitionParams& p) {
  Dentition out;
  std::vector<glm::dvec3> labial[2];
  const ToothType order[7] = {ToothType::CentralIncisor, ToothType::LateralIncisor, ToothType::Canine,
                              ToothType::FirstPremolar,  ToothType::SecondPremolar, ToothType::FirstMolar,
                              ToothType::SecondMolar};
  uint32_t rng = noise::hash(p.seed * 2654435761u + 1u);
  auto rnd = [&]() { rng = noise::hash(rng + 0x9e3779b9u); return noise::rand01(rng) * 2.0 - 1.0; };
  int toothIndex = 0;
  for (int arch = 0; arch < 2; ++arch) {
    const bool upper = arch == 0;
    const double scale = upper ? 1.0 : 0.93;
    const double hw = 0.5 * p.archWidth * scale * 1.08, depth = p.archDepth * scale;
    // Upper crowns hang down from y = +overbite/2 gum line... the occlusal plane is y = 0:
    // upper incisal edges at −overbite/2, lower at +overbite/2 (they overlap by the overbite).
    const double zShift = upper ? 0.0 : -p.overjet;
    for (int side = -1; side <= 1; side += 2) {
      double s = 0.0;
      for (int k = 0; k < 7; ++k) {
        ToothSize size = toothSize(order[k], upper);
        const double var = p.variation;
        const double sizeJitter = 1.0 + 0.03 * var * rnd();
        size.length *= sizeJitter;
        size.width *= sizeJitter;
        size.depth *= sizeJitter;
        const double centreS = s + 0.5 * size.width;
        s += size.width;
        double x, z, tx, tz;
        archPoint(centreS, hw, depth, p.archShape, x, z, tx, tz);
        ArchFrame f;
        const double spee = p.curveOfSpee * std::pow(std::min(1.0, x / hw), 2.0);
        const double edgeY = (upper ? -0.5 : 0.5) * p.overbite + (upper ? 1 : -1) * spee;
        const glm::dvec3 up = upper ? glm::dvec3(0, -1, 0) : glm::dvec3(0, 1, 0);
        f.tangent = glm::normalize(glm::dvec3(side * tx, 0, tz));
        glm::dvec3 outward = glm::normalize(glm::dvec3(side * -tz, 0, tx));
        // crown centre sits half a labiolingual depth inside the arch line (the arch runs along the labial faces)
        f.origin = glm::dvec3(side * x, edgeY - up.y * size.length, z + zShift) - outward * (0.5 * size.depth);
        // per-tooth rotation about the crown axis and a small tip
        const double rot = glm::radians(3.0 * var * rnd()), tip = glm::radians(2.0 * var * rnd());
        const glm::dvec3 t2 = std::cos(rot) * f.tangent + std::sin(rot) * outward;
        outward = glm::normalize(-std::sin(rot) * f.tangent + std::cos(rot) * outward);
        f.tangent = glm::normalize(t2);
        f.up = glm::normalize(up + tip * f.tangent);
        f.outward = outward;
        // mirror handedness on the left side so crown meshes stay outward facing
        if (side < 0) f.tangent = -f.tangent;
        const double wear = std::clamp(p.wear * (1.0 + 0.3 * rnd()), 0.0, 1.0);
        appendTooth(out.teeth, order[k], size, f, wear, k < 5 ? &labial[arch] : nullptr, toothIndex++);
      }
    }
  }
  // Mirroring the tangent on one side flips triangle winding there; fix per triangle by the normals.
  for (size_t i = 0; i < out.teeth.indices.size(); i += 3) {
    auto& idx = out.teeth.indices;
    const glm::vec3 a = out.teeth.positions[idx[i]], b = out.teeth.positions[idx[i + 1]], c = out.teeth.positions[idx[i + 2]];
    const glm::vec3 n = out.teeth.normals[idx[i]] + out.teeth.normals[idx[i + 1]] + out.teeth.normals[idx[i + 2]];
    if (glm::dot(glm::cross(b - a, c - a), n) < 0) std::swap(idx[i + 1], idx[i + 2]);
  }
  for (int arch = 0; arch < 2; ++arch) out.cylinders[arch] = fitCylinder(labial[arch], glm::dvec3(0, 1, 0));

  // Gums: one strip per arch following the arch curve, an inverted U over the alveolar ridge with
  // a scalloped margin (papillae rise between the teeth).
  for (int arch = 0; arch < 2; ++arch) {
    const bool upper = arch == 0;
    const double scale = upper ? 1.0 : 0.93;
    const double hw = 0.5 * p.archWidth * scale * 1.08, depth = p.archDepth * scale;
    const double zShift = upper ? 0.0 : -p.overjet;
    const double dir = upper ? 1.0 : -1.0;  // towards the roots
    double total = 0;
    for (int k = 0; k < 7; ++k) total += toothSize(order[k], upper).width;
    const int nu = 160, nv = 24;
    const uint32_t base = uint32_t(out.gums.positions.size());
    for (int i = 0; i <= nu; ++i) {
      const double sArc = (double(i) / nu * 2.0 - 1.0) * (total + 2.0);
      const double side = sArc < 0 ? -1.0 : 1.0;
      double x, z, tx, tz;
      archPoint(std::abs(sArc), hw, depth, p.archShape, x, z, tx, tz);
      const glm::dvec3 centre(side * x, 0, z + zShift);
      const glm::dvec3 outward = glm::normalize(glm::dvec3(side * -tz, 0, tx));
      // tooth boundaries along the arch: papillae there
      double acc = 0, scallop = 0;
      for (int k = 0; k < 7; ++k) {
        const double w = toothSize(order[k], upper).width;
        const double c = acc + 0.5 * w;
        scallop = std::max(scallop, 1.0 - std::min(1.0, std::abs(std::abs(sArc) - c) / (0.5 * w)));
        acc += w;
      }
      const double papilla = 2.5 * (1.0 - scallop) * (1.0 - scallop);
      const double spee = p.curveOfSpee * std::pow(std::min(1.0, x / hw), 2.0);
      const double crown = upper ? toothSize(ToothType::CentralIncisor, true).length : 9.0;
      const double margin = dir * (0.5 * p.overbite + crown * 0.78 + spee) - dir * papilla;
      // the crowns' centre line lies half a tooth depth inside the arch line
      const double toothHalf = 0.5 * (std::abs(sArc) > total * 0.62 ? 10.5 : (std::abs(sArc) > total * 0.3 ? 8.0 : 6.5)) * scale;
      const glm::dvec3 toothLine = centre - outward * toothHalf;
      const double gumHalf = toothHalf + 1.0;
      for (int j = 0; j <= nv; ++j) {
        // v from the labial margin (a = 0), over the alveolar ridge, to the lingual margin (a = π)
        const double a = kPi * double(j) / nv;
        const glm::dvec3 pos = toothLine + outward * (std::cos(a) * gumHalf) +
                               glm::dvec3(0, margin + dir * std::sin(a) * 9.0, 0);
        glm::dvec3 nrm = glm::normalize(outward * std::cos(a) + glm::dvec3(0, dir * std::sin(a), 0));
        out.gums.positions.push_back(glm::vec3(pos));
        out.gums.normals.push_back(glm::vec3(nrm));
        out.gums.uvs.push_back({(float(arch) + 0.999f * float(i) / nu) * 0.5f, float(j) / nv});
        out.gums.tangents.push_back({float(outward.z), 0, float(-outward.x), 1});
      }
    }
    for (int i = 0; i < nu; ++i)
      for (int j = 0; j < nv; ++j) {
        const uint32_t a = base + i * (nv + 1) + j, b = a + 1, c = a + (nv + 1), d = c + 1;
        out.gums.indices.insert(out.gums.indices.end(), {a, b, d, a, d, c});
      }
  }
  for (size_t i = 0; i < out.gums.indices.size(); i += 3) {
    auto& idx = out.gums.indices;
    const glm::vec3 a = out.gums.positions[idx[i]], b = out.gums.positions[idx[i + 1]], c = out.gums.positions[idx[i + 2]];
    const glm::vec3 n = out.gums.normals[idx[i]] + out.gums.normals[idx[i + 1]] + out.gums.normals[idx[i + 2]];
    if (glm::dot(glm::cross(b - a, c - a), n) < 0) std::swap(idx[i + 1], idx[i + 2]);
  }
  return out;
}

Cylinder fitCylinder(const std::vector<glm::dvec3>& pts, const glm::dvec3& axisGuess) {
  Cylinder best;
  if (pts.size() < 6) {
    best.axis = glm::normalize(axisGuess);
    return best;
  }
  glm::dvec3 mean(0.0);
  for (auto& p : pts) mean += p;
  mean /= double(pts.size());
  // For an axis direction, fit the circle in the perpendicular plane; return the geometric residual.
  auto fitFor = [&](const glm::dvec3& axis, Cylinder& c) {
    const glm::dvec3 e1 = glm::normalize(std::abs(axis.x) < 0.9 ? glm::cross(axis, glm::dvec3(1, 0, 0))
                                                                : glm::cross(axis, glm::dvec3(0, 1, 0)));
    const glm::dvec3 e2 = glm::cross(axis, e1);
    // Kåsa: minimise Σ (u² + v² + D u + E v + F)² — linear least squares (3×3 normal equations).
    glm::dmat3 A(0.0);
    glm::dvec3 b(0.0);
    std::vector<glm::dvec2> uv;
    uv.reserve(pts.size());
    for (auto& p : pts) {
      const glm::dvec3 d = p - mean;
      const double u = glm::dot(d, e1), v = glm::dot(d, e2);
      uv.push_back({u, v});
      const glm::dvec3 row(u, v, 1.0);
      A += glm::outerProduct(row, row);
      b += row * -(u * u + v * v);
    }
    const glm::dvec3 sol = glm::inverse(A) * b;
    glm::dvec2 centre(-sol.x / 2, -sol.y / 2);
    double r = std::sqrt(std::max(0.0, centre.x * centre.x + centre.y * centre.y - sol.z));
    // A few Gauss-Newton steps on the geometric distances | |q - centre| - r |.
    for (int it = 0; it < 10; ++it) {
      glm::dmat3 J(0.0);
      glm::dvec3 g(0.0);
      for (auto& q : uv) {
        const glm::dvec2 d = q - centre;
        const double l = std::max(glm::length(d), 1e-12);
        const double res = l - r;
        const glm::dvec3 jr(-d.x / l, -d.y / l, -1.0);
        J += glm::outerProduct(jr, jr);
        g += jr * res;
      }
      const glm::dvec3 step = glm::inverse(J) * g;
      centre -= glm::dvec2(step.x, step.y);
      r -= step.z;
    }
    double sse = 0;
    for (auto& q : uv) {
      const double e = glm::length(q - centre) - r;
      sse += e * e;
    }
    c.axis = axis;
    c.point = mean + centre.x * e1 + centre.y * e2;
    c.radius = r;
    return sse;
  };
  // Refine the axis direction: coordinate search on two tilt angles with shrinking steps.
  const glm::dvec3 g0 = glm::normalize(axisGuess);
  const glm::dvec3 t1 = glm::normalize(std::abs(g0.x) < 0.9 ? glm::cross(g0, glm::dvec3(1, 0, 0))
                                                             : glm::cross(g0, glm::dvec3(0, 1, 0)));
  const glm::dvec3 t2 = glm::cross(g0, t1);
  double a = 0, bb = 0, step = 0.2;
  auto axisAt = [&](double x, double y) { return glm::normalize(g0 + std::tan(x) * t1 + std::tan(y) * t2); };
  double bestErr = fitFor(axisAt(a, bb), best);
  while (step > 1e-6) {
    bool improved = false;
    for (auto [dx, dy] : {std::pair{step, 0.0}, {-step, 0.0}, {0.0, step}, {0.0, -step}}) {
      Cylinder c;
      const double e = fitFor(axisAt(a + dx, bb + dy), c);
      if (e < bestErr) {
        bestErr = e;
        best = c;
        a += dx;
        bb += dy;
        improved = true;
        break;
      }
    }
    if (!improved) step *= 0.5;
  }
  if (glm::dot(best.axis, g0) < 0) best.axis = -best.axis;
  return best;
}

}  // namespace eyetooth
