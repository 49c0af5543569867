// The procedural colours of shaders/teeth.frag on the CPU (the path tracer's teeth, gums and
// tongue, render/offline/path_tracer.h): dentin near the gum line, enamel above, translucent
// incisal edges, per-tooth shade, perikymata, stain; the soft tissue's mottling. Same hashes
// (hash12, valueNoise) in float, so both renderers colour the same teeth.
#pragma once
#include <glm/glm.hpp>

#include "render/core/scene_parts.h"

namespace eyetooth {

class Look;

// Crown height h (0 gum line .. 1 incisal edge) and tooth id (0..1) of a point on a tooth, as
// teeth.frag derives them: from the crown layout (crownUv: the part's UVs for the generated
// dentition, MeshData::layoutUvs for loaded teeth) or from object-space height and azimuth.
void toothCrownAt(const SceneDentition& d, const glm::vec2& crownUv, const glm::vec3& pObj, bool isTooth, float& h,
                  float& toothId);

// teeth.frag's toothAlbedo(pObj, h, toothId): linear albedo.
glm::vec3 toothAlbedoAt(const Look& look, const glm::vec3& pObj, float h, float toothId);

// The gums' and tongue's albedo: `tissue` (the group's colour, times an albedo map) mottled by
// 0.9 + 0.2 valueNoise(0.8 pObj).
glm::vec3 mouthTissueAlbedoAt(const glm::vec3& tissue, const glm::vec3& pObj);

}  // namespace eyetooth
