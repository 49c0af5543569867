// Where eyetooth keeps what it can make again (generated textures, prefiltered environments,
// bakes, the editor's program record): $EYETOOTH_CACHE_DIR/SUB, else $XDG_CACHE_HOME/eyetooth/SUB,
// else ~/.cache/eyetooth/SUB; "" when none of them is set. An empty variable counts as unset.
#pragma once
#include <string>

namespace eyetooth {

std::string eyetoothCacheDir(const std::string& sub);

}  // namespace eyetooth
