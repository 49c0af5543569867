#include "tests/test_looks.h"

namespace eyetooth::test {

Look sphereLook() {
  Look look;
  look.setI(P::scene_model, 0);
  look.setV3(P::camera_position, {0, 0, 4});
  look.setV3(P::camera_target, {0, 0, 0});
  look.setF(P::camera_fov, 30.0f);
  return look;
}

}  // namespace eyetooth::test
