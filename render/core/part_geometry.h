// Data the small parts' shaders derive from a part's own geometry (GL-free; docs/SMALL_PARTS.md):
// the open rim of an eye-occlusion shell, the strand coordinates of eyelash cards, and which
// vertices of a gums part are tongue. The GL scene (render/gl/scene.cpp) computes them once per
// mesh (every blendshape state is a new mesh) and the shaders, the shadow pass and CPU twins
// read the same numbers.
#pragma once
#include <glm/glm.hpp>
#include <vector>

#include "render/core/mesh_data.h"
#include "shaders/common_constants.h"

namespace eyetooth {

struct SceneDentition;

// The boundary of an eye-occlusion shell: the shell covers the eye opening and its open
// edge runs along the lid margins, so the distance from a point of the shell to this rim is
// the distance to the lids and corners (shaders/eye_occlusion.frag).
struct OcclusionRim {
  // Object space; w = loop index. Each loop is closed (its first point repeated at its end);
  // consecutive points with the same w are the rim's segments. At most ET_RIM_MAX_POINTS.
  std::vector<glm::vec4> points;
  // Per loop (at most ET_RIM_MAX_LOOPS): xyz the loop's centroid, w the largest distance from
  // the rim of any point of the shell inside it (mm: the half-height of the eye opening).
  std::vector<glm::vec4> loops;
  // Per loop: half the loop's extent along object x, y, z (y: half the opening's height).
  std::vector<glm::vec4> loopExtent;
  bool empty() const { return loops.empty(); }
};

// Welds the shell's vertices by position (UV seams are not rims), chains the edges used by
// one triangle into loops, and measures each loop's depth over the shell's vertices and
// triangle centroids. Loops with fewer than 3 points are dropped; a loop with more points than
// its share of ET_RIM_MAX_POINTS is resampled evenly.
OcclusionRim occlusionRim(const MeshData& shell);

// Distance from p (object space) to the nearest rim segment, and that segment's loop (-1 when
// the rim is empty): the CPU twin of rimDistance() in shaders/eye_occlusion.frag.
float rimDistance(const OcclusionRim& rim, const glm::vec3& p, int* loop = nullptr);

// The occlusion mask in [0,1] at p: 1 on the rim, easing to 0 at `softness` of the loop's depth,
// weighted down towards the lower lid by lowerLid (1: as dark as the upper lid).
// CPU twin of occlusionMask() in shaders/eye_occlusion.frag.
float occlusionMask(const OcclusionRim& rim, const glm::vec3& p, float softness, float lowerLid);

// Strand coordinates of lash cards, one per vertex (the ET_ATTR_PART_DATA attribute):
// x = position along the lid from the card's end (mm), y = root (0) to tip (1) across the
// card, z = x normalized to the card's length (0..1), w = card index + 1, negative on a lower
// lid's card (its strands run more down than out: sparser, shorter lashes). Cards are the part's
// UV islands (triangles connected through shared vertices); within each the UV axis with
// the shorter extent in space runs root to tip (lashes are shorter than the lid), and the
// root is the end further back along `front` (lashes grow out of the lid, towards the front
// of the face). Coordinates are affine in UV, so they interpolate exactly.
std::vector<glm::vec4> lashStrandCoordinates(const MeshData& cards, const glm::vec3& front);

// Per vertex of a gums part: x = 1 on the tongue, 0 on gums, palate and the rest of the mouth.
// The tongue is the UV island (the ICT-FaceKit's M_GumsTongue unwraps it as one) with the
// largest area whose centroid lies inside the lower arch of `dentition` (nearer the lower
// cylinder's axis than the lower teeth's mean distance, below the occlusal plane) and that
// never rises to the upper arch's gum line. All zeros when none qualifies (gums only).
// `teeth`: the dentition's teeth meshes, in the same object space as `gums`.
std::vector<glm::vec4> tongueMask(const MeshData& gums, const SceneDentition& dentition,
                                  const std::vector<const MeshData*>& teeth);

}  // namespace eyetooth
