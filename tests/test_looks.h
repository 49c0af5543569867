// Looks the tests start from.
#pragma once
#include "render/params.h"

namespace eyetooth::test {

// The defaults with the reference sphere in view (scene.model = sphere, camera at
// (0, 0, 4) looking at the origin, 30° FOV): the setting of the sphere tests.
Look sphereLook();

}  // namespace eyetooth::test
