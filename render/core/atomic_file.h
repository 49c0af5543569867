// The one way the project writes a file (presets, images, EXR frames, manifests, meshes, the
// MP4): a new temporary file beside the target, created with O_CREAT | O_EXCL | O_NOFOLLOW under
// an unpredictable name (".<name>.tmp<pid>.<random>": a symlink or file planted at a guessable
// name is never followed or reused), written, fsync'd, renamed over the target, and the folder
// fsync'd. An interrupted write never damages the previous file or leaves a partial final name.
#pragma once
#include <set>
#include <string>

namespace eyetooth {

class AtomicFile {
public:
  explicit AtomicFile(const std::string& path);  // creates the temporary; throws naming `path`
  ~AtomicFile();                                 // without commit(): the temporary is removed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  int fd() const { return fd_; }                         // for a child process (ffmpeg) to write
  const std::string& temporaryPath() const { return temp_; }
  void write(const void* data, size_t size);             // throws naming the target
  void commit();                                         // fsync, close, rename, fsync the folder

private:
  std::string path_, temp_;
  int fd_ = -1;
  bool committed_ = false;
};

// AtomicFile + write + commit. Throws std::runtime_error naming the file; the target is
// untouched then.
void writeFileAtomically(const std::string& path, const std::string& contents);
void writeFileAtomically(const std::string& path, const void* data, size_t size);

// Whether `name` is a temporary AtomicFile made for one of `finalNames`; `pid` is its writer.
bool isAtomicTemporaryOf(const std::string& name, const std::set<std::string>& finalNames, long& pid);

// Reads a whole regular file; throws std::runtime_error naming the file. Refuses anything
// else (a directory, FIFO, device or socket: /dev/zero would never end, a FIFO would block)
// and files larger than maxBytes, counting the bytes read, not only the size stat reports.
std::string readFile(const std::string& path, size_t maxBytes = size_t(64) << 20);

// "" when `path` (after symlinks) is a regular file, else why not: "no such file",
// "is a directory", "is not a regular file (a FIFO, device or socket)".
std::string regularFileError(const std::string& path);

}  // namespace eyetooth
