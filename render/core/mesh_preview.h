// A big mesh's preview triangles: the editor's interaction frames draw them instead of the
// full index list (issue 14: a 500k-triangle scan ran its camera drag at 18 fps on llvmpipe,
// whatever the frame's size, since every vertex is shaded; its warm-up frame's surface pass was
// one 136 ms UI frame).
//
// Vertex clustering (Rossignac & Borrel 1993, "Multi-resolution 3D approximations for rendering
// complex scenes"): space is cut into cubic cells, every vertex of a cell is replaced by one of
// them (the one nearest the cell's mean position), and the triangles that collapse (two corners
// in one cell) or repeat are dropped. The result indexes the *same* vertex array, so it shares
// the mesh's vertex buffer and attributes (uvs, tangents, the part's data) and follows its
// blendshapes; it never adds a vertex. Orientation (winding) is kept.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "render/core/shading_models.h"

namespace eyetooth {

// Meshes of more triangles than this get preview triangles (the ICT head's parts: 28k in all).
constexpr size_t kPreviewMinTriangles = 100000;
// About how many triangles a preview aims at: ~1.3 a pixel of a 1280×720 viewport's interaction
// frame at divisor 5 (256×144).
constexpr size_t kPreviewTargetTriangles = 50000;

// The models whose parts get and draw preview triangles: skin and generic surfaces. Clustering
// merges surfaces closer than a cell, which walled a subdivided head's gums over its teeth, and
// the eyes' parts are small.
inline bool modelTakesPreview(ShadingModel m) { return m == ShadingModel::Skin || m == ShadingModel::Generic; }

// Triangles (3 indices each, into `positions`) approximating `indices` with about
// `targetTriangles` of them (within a factor of ~1.5 either way for a closed, evenly tessellated
// surface; a surface that clusters to fewer keeps what it has). Empty when `indices` has no more
// than `targetTriangles` triangles. Indices out of range are skipped, never read.
std::vector<uint32_t> previewTriangles(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices,
                                       size_t targetTriangles = kPreviewTargetTriangles);

}  // namespace eyetooth
