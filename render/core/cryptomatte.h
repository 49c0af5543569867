// Cryptomatte mattes for compositors (Psyop's open specification, v1.2.0): per pixel the ids
// that cover it most, each with its coverage, so Nuke/Fusion/Resolve pick any material as
// an antialiased matte. Ids are the MurmurHash3_x86_32 of a name stored as a float32 whose
// exponent is never 0 or 255 (no denormals, inf or NaN); the EXR header carries the layer's
// name, hash and conversion and a manifest of name -> hash. GL-free.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "render/core/image.h"

namespace eyetooth {

uint32_t murmurHash3_32(std::string_view data, uint32_t seed = 0);
// The hash of `name` as Cryptomatte's float id ("uint32_to_float32").
float cryptomatteId(std::string_view name);
// 8 hex digits of the hash (the manifest's values).
std::string cryptomatteHex(std::string_view name);

// The `ranks` most covering ids of each output pixel from `ids` at s·w × s·h (channel 0: the
// id as an integer-valued float, channel `coveredChannel` > 0 where a surface was hit; 0
// elsewhere), with coverage = samples of that id / s². `nameOf(id)` names an id ("" skips
// it). Returns w × h × (2·ranks) channels: id0, coverage0, id1, coverage1, ...
Image cryptomatteRanks(const Image& ids, int s, int ranks, int coveredChannel,
                       const std::function<std::string(int)>& nameOf);

// Header attributes of one Cryptomatte layer: cryptomatte/<key>/{name,hash,conversion,manifest}.
std::vector<std::pair<std::string, std::string>> cryptomatteAttributes(const std::string& layer,
                                                                       const std::vector<std::string>& names);

}  // namespace eyetooth
