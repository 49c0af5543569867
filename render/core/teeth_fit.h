// Fitting the dentition model to loaded teeth: the teeth meshes are split into teeth
// (connected components, welded by position), each tooth goes to the upper or lower arch by
// which side of the occlusal plane its centroid lies (two-means on the centroids' heights),
// each vertex gets its crown height (from the tooth's gum line, measured where the gums
// touch it, to its incisal edge or cusp tip), and the spec's cylinder (1.2.4) is fitted per
// arch to the labial/buccal crown faces. The result is written as the generated dentition's
// UV layout (render/core/teeth_model.h), so teeth.frag shades loaded and generated teeth alike.
#pragma once
#include <glm/glm.hpp>
#include <vector>

#include "render/core/mesh_data.h"
#include "render/core/teeth_model.h"

namespace eyetooth {

struct DentitionFit {
  Cylinder cylinders[2];        // [0] upper arch, [1] lower, in the meshes' space
  int teeth[2] = {0, 0};        // teeth (components) found per arch
  double occlusal = 0.0;        // height (along up) of the plane between the arches: the mean of the arches' tip heights
  double lowest = 0.0, highest = 0.0;  // the teeth's extent along up (root ends)
  double gumLine[2] = {0, 0};   // mean gum-line height per arch
  double crownLength[2] = {0, 0};  // mean visible crown length per arch (gum line to edge), mm
  bool byComponents = false;    // false: a single component, split per vertex at `occlusal`
  // Per teeth mesh, per vertex: the generated layout. x: upper arch in [0, 0.5), lower in
  // [0.5, 1), tooth by tooth along the arch; y: crown height, 1 at the edge, 0.2 at the gum line
  // (where the generated dentition's gums meet its crowns), 0 on the roots beyond.
  std::vector<std::vector<glm::vec2>> uvs;
};

// `gums` may be empty (then the gum line sits at 45 % of each tooth's length from its edge).
// `up` points from the lower arch to the upper. Needs at least 20 teeth vertices.
DentitionFit fitDentition(const std::vector<const MeshData*>& teeth, const std::vector<const MeshData*>& gums,
                          const glm::dvec3& up = glm::dvec3(0, 1, 0));

}  // namespace eyetooth
