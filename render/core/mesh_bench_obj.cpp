// writeBenchmarkObj: a large, valid OBJ for timing importMesh (docs/HEADS.md).
#include <cmath>
#include <cstdio>

#include "render/core/atomic_file.h"
#include "render/core/mesh_import.h"

namespace eyetooth {

void writeBenchmarkObj(const std::string& path, size_t triangles) {
  const int rings = std::max(2, int(std::ceil(std::sqrt(double(triangles) / 4.0))));
  const int segments = 2 * rings;
  constexpr double kRadiusCm = 12.0, kPi = 3.14159265358979323846;
  std::string out;
  out.reserve(size_t(segments + 1) * (rings + 1) * 90 + size_t(segments) * rings * 60);
  char line[160];
  out += "# eyetooth writeBenchmarkObj: UV sphere, centimetres\n";
  for (int r = 0; r <= rings; ++r)
    for (int s = 0; s <= segments; ++s) {
      const double th = kPi * (1.0 - double(r) / rings), ph = 2.0 * kPi * s / segments;
      const double x = std::sin(th) * std::sin(ph), y = std::cos(th), z = std::sin(th) * std::cos(ph);
      int n = std::snprintf(line, sizeof line, "v %.6f %.6f %.6f\nvt %.6f %.6f\nvn %.5f %.5f %.5f\n", kRadiusCm * x,
                            kRadiusCm * y, kRadiusCm * z, double(s) / segments, double(r) / rings, x, y, z);
      out.append(line, size_t(n));
    }
  const int row = segments + 1;
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const int a = r * row + s + 1, b = a + 1, c = a + row + 1, d = a + row;
      int n = std::snprintf(line, sizeof line, "f %d/%d/%d %d/%d/%d %d/%d/%d %d/%d/%d\n", a, a, a, b, b, b, c, c, c, d,
                            d, d);
      out.append(line, size_t(n));
    }
  writeFileAtomically(path, out);
}

}  // namespace eyetooth
