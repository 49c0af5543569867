// Catmull-Clark subdivision of one part's polygons with OpenSubdiv Far (uniform
// refinement): positions and blendshape deltas as vertex primvars, UVs face-varying.
#pragma once
#include <string>
#include <vector>

#include "render/core/mesh_import_internal.h"

namespace eyetooth::meshio {

// The refined part: quads over its own arrays; `source` points into this object
// (not copyable once filled: it is filled in place).
struct RefinedPolys {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec2> uvs;
  std::vector<std::vector<glm::vec3>> deltas;  // per entry of source.targets
  PolySource source;
  PolyFaces faces;
  size_t droppedFaces = 0;  // faces with fewer than 3 distinct corners
  RefinedPolys() = default;
  RefinedPolys(const RefinedPolys&) = delete;
  RefinedPolys& operator=(const RefinedPolys&) = delete;
};

// `levels` 1..3. File normals are dropped (recomputed from the refined surface).
// Returns false with `why` when OpenSubdiv refuses the topology.
bool subdividePolys(const PolySource& src, const PolyFaces& faces, int levels, RefinedPolys& out, std::string& why);

}  // namespace eyetooth::meshio
