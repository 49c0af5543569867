// Looks the tests start from.
#pragma once
#include <map>
#include <vector>

#include "render/core/image.h"
#include "render/core/params.h"

namespace eyetooth::test {

// The defaults with the reference sphere in view (scene.model = sphere, camera at
// (0, 0, 4) looking at the origin, 30° FOV): the setting of the sphere tests.
Look sphereLook();

// Pixels whose view ray meets the unit sphere with n·v > 0.25: away from the
// silhouette, where the tessellated mesh and the analytic sphere disagree about coverage.
std::vector<unsigned char> sphereInteriorMask(const Look& look, int w, int h);

// Pixels per ET_MATERIAL_* id in a material AOV (Renderer::readAov(Aov::MaterialId)).
std::map<int, int> materialCounts(const Image& materialAov);

}  // namespace eyetooth::test
