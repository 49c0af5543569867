// Built when EYETOOTH_BUILD_EDITOR is OFF: the editor is not part of this binary.
#include "app/commands.h"

namespace eyetooth {

int cmdEdit(const std::vector<std::string>&) {
  printError("edit: this eyetooth was built without the editor (EYETOOTH_BUILD_EDITOR=OFF)");
  return kExitFailure;
}

}  // namespace eyetooth
