// Which part of a scene a world-space ray hits: the editor's click-to-select in the
// viewport (app/editor/viewport.cpp), GL-free so a CPU test covers it.
#pragma once
#include <glm/vec3.hpp>
#include <vector>

#include "render/core/scene_parts.h"

namespace eyetooth {

struct PartHit {
  int part = -1;   // index into SceneParts::parts
  float t = 0.0f;  // ray parameter: the hit is origin + t * dir (world units when |dir| = 1)
};

// Every visible part the ray hits (each part once, at its nearest hit), nearest first.
// Triangles are tested in the part's object space (Möller & Trumbore 1997, both sides),
// so a part's transform may scale or mirror it.
std::vector<PartHit> pickParts(const SceneParts& scene, glm::vec3 rayOrigin, glm::vec3 rayDir);

// The nearest visible part the ray hits, or -1; *tHit gets its ray parameter.
int pickPart(const SceneParts& scene, glm::vec3 rayOrigin, glm::vec3 rayDir, float* tHit = nullptr);

}  // namespace eyetooth
