// Atomic file replacement: write a temporary file beside the target, flush it
// to disk, then rename it over the target. An interrupted save never damages
// the previous file.
#pragma once
#include <string>

namespace eyetooth {

// Throws std::runtime_error naming the file on failure; the target is untouched then.
void writeFileAtomically(const std::string& path, const std::string& contents);

// Reads a whole file; throws std::runtime_error naming the file. Refuses files
// larger than maxBytes.
std::string readFile(const std::string& path, size_t maxBytes = size_t(64) << 20);

}  // namespace eyetooth
