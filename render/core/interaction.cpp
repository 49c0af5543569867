#include "render/core/interaction.h"

#include <algorithm>

namespace eyetooth {

InteractionFrame interactionFrame(const Look&, int width, int height) {
  InteractionFrame f;
  f.width = std::max(1, width / 2);
  f.height = std::max(1, height / 2);
  return f;
}

}  // namespace eyetooth
