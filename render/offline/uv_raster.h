// A part's UV layout as sample points: one surface point per texel centre that a triangle
// covers (the texture-space "camera" of the Virtual Light Stage, spec 2.1), with its world
// position, frame and area, plus gutter dilation so mipmaps never fetch unbaked texels.
// Image convention: row 0 at the top, texel (x, y) <-> uv ((x + .5) / W, 1 - (y + .5) / H)
// (what render/gl/scene.cpp uploads); a part whose UVs sit in another unit tile (UDIM-like,
// e.g. ICT's M_BackHead at u 1..2) is baked in its own tile, uv - floor(centroid).
#pragma once
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "render/core/mesh_data.h"

namespace eyetooth {

struct UvLayout {
  int size = 0;                  // width = height, texels
  glm::vec2 tile{0.0f};          // the unit tile baked: uv - tile in [0,1]^2
  std::vector<int> prim;         // per texel: the covering triangle, -1 uncovered
  std::vector<glm::vec3> position, normal, tangent, geometricNormal;  // world; unit vectors (tangent orthogonal to normal)
  std::vector<float> bitangentSign;  // +-1 (MeshData tangent w)
  std::vector<float> area;       // world area of the texel's footprint on the surface (units^2)
  glm::vec2 unitsPerUv{1.0f};    // mean world length of one unit of u and of v (for UV-space detail in mm)
  size_t covered = 0;            // texels with a triangle
  size_t overlapping = 0;        // covered texels that more than one triangle claims (mirrored/stacked UVs)
  double texelWorldSize() const;  // sqrt(mean texel area), units
  size_t index(int x, int y) const { return size_t(y) * size_t(size) + size_t(x); }
};

// Why `mesh`'s UVs cannot be baked in ("" when they can): none, or every UV triangle degenerate.
std::string uvLayoutProblem(const MeshData& mesh);

// Rasterizes `mesh`'s UV layout under object->world `xf`. Returns "" or a one-line reason the
// layout cannot be baked (no UVs, all UV triangles degenerate, nothing inside the tile).
std::string rasterizeUvLayout(const MeshData& mesh, const glm::mat4& xf, int size, UvLayout& out);

// Grows the covered texels' values `gutter` texels outward: each pass fills every uncovered
// texel that has filled 8-neighbours with their mean. `data` holds `channels` floats per texel;
// `filled` starts as the coverage and ends with the dilated footprint.
void dilate(std::vector<float>& data, int channels, int size, std::vector<char>& filled, int gutter);

}  // namespace eyetooth
