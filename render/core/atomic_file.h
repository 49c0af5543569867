// Atomic file replacement: write a temporary file beside the target, flush it
// to disk, then rename it over the target. An interrupted save never damages
// the previous file.
#pragma once
#include <string>

namespace eyetooth {

// Throws std::runtime_error naming the file on failure; the target is untouched then.
void writeFileAtomically(const std::string& path, const std::string& contents);

// Reads a whole regular file; throws std::runtime_error naming the file. Refuses anything
// else (a directory, FIFO, device or socket: /dev/zero would never end, a FIFO would block)
// and files larger than maxBytes, counting the bytes read, not only the size stat reports.
std::string readFile(const std::string& path, size_t maxBytes = size_t(64) << 20);

// "" when `path` (after symlinks) is a regular file, else why not: "no such file",
// "is a directory", "is not a regular file (a FIFO, device or socket)".
std::string regularFileError(const std::string& path);

}  // namespace eyetooth
