// Triangle meshes on the CPU: generators, loaders, the CPU reference and the
// offline tools share this layout (no GL). The GPU copy is render/gl/mesh.h.
#pragma once
#include <glm/glm.hpp>
#include <cstdint>
#include <vector>

namespace eyetooth {

// A blendshape's effect on one mesh, sparse: only the vertices it moves.
struct MorphTarget {
  int target = 0;                        // index into the asset's blendshape names (ImportedAsset::morphNames)
  std::vector<uint32_t> indices;         // vertices moved, ascending
  std::vector<glm::vec3> deltaPositions; // per index, same units as positions
  std::vector<glm::vec3> deltaNormals;   // per index (unnormalized difference), or empty
};

struct MeshData {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec2> uvs;
  // Loaded teeth: the dentition fit's crown layout per vertex (x: arch and tooth, y: crown height;
  // render/core/teeth_fit.h), beside the file's own uvs (which the baked maps use). Else empty.
  std::vector<glm::vec2> layoutUvs;
  std::vector<glm::vec4> tangents;   // xyz tangent, w handedness
  std::vector<uint32_t> indices;     // triangles
  // A big mesh's preview triangles over the same vertices (render/core/mesh_preview.h; the
  // editor's interaction frames draw them), made where the file is imported (SceneAssetRequest::
  // previews); empty: none. Whatever changes `indices` or moves the vertices (blendshapes) drops
  // them.
  std::vector<uint32_t> previewIndices;
  std::vector<MorphTarget> morphs;   // blendshapes that move this mesh (none: empty)
};

// Positions and normals with blendshape weights applied: p = p0 + sum_i w_i dp_i,
// n = normalize(n0 + sum_i w_i dn_i). `weights` is indexed by MorphTarget::target
// (missing entries are 0). Writes into `out` (resized to the mesh's vertex count).
void applyMorphs(const MeshData& mesh, const std::vector<float>& weights, std::vector<glm::vec3>& positions,
                 std::vector<glm::vec3>& normals);

// UV sphere centred at the origin: `segments` around y, `rings` from pole to pole.
// u runs with longitude (0 at +z... increasing towards +x), v from the south pole (0) to the north (1).
MeshData makeUvSphere(float radius, int segments, int rings);

}  // namespace eyetooth
