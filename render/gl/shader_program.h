// Compiled GLSL programs, built from ShaderSources with the shared prelude
// (#version, variant #defines, common_constants.h, the look uniforms), with hot
// reload: a program whose files changed is rebuilt, and if the rebuild fails the
// last good program keeps rendering while the error is reported.
#pragma once
#include <memory>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "render/gl/gl.h"
#include "render/gl/shader_source.h"

namespace eyetooth {

class Look;

struct ProgramDesc {
  std::string vert, frag;              // file names under shaders/
  std::vector<std::string> defines;    // "NAME" or "NAME VALUE"
  std::string key() const;
};

class ShaderProgram {
public:
  GLuint id() const { return id_; }
  GLint uniform(const char* name);     // cached glGetUniformLocation
  // Uploads every look parameter this program uses.
  void uploadLook(const Look& look);
  // Whether the program reads look parameter `index` (after the first uploadLook()).
  bool usesLookParam(size_t index) const { return index < lookLocations_.size() && lookLocations_[index] >= 0; }
  // Every file the program was built from (shaders/ names), includes first-seen order.
  const std::vector<std::string>& files() const { return files_; }

private:
  friend class ShaderLibrary;
  GLuint id_ = 0;
  std::unordered_map<std::string, GLint> uniforms_;
  std::vector<GLint> lookLocations_;    // per parameter, -1 when unused
  std::vector<std::string> files_;      // every file the program was built from
  std::vector<int64_t> stamps_;
};

class ShaderLibrary {
public:
  explicit ShaderLibrary(ShaderSources sources);
  ~ShaderLibrary();
  ShaderLibrary(const ShaderLibrary&) = delete;
  ShaderLibrary& operator=(const ShaderLibrary&) = delete;

  // Builds on first use. Throws std::runtime_error (file:line messages) when
  // the program has never compiled successfully.
  ShaderProgram& get(const ProgramDesc& desc);

  // The key (ProgramDesc::key(): "vert|frag|define|...") of every program get() has returned, in
  // the order of their first use: what the editor records at exit so that its next start builds
  // them in the UI frames spent waiting for the scene's textures, not in the first frames' steps
  // (app/editor/viewport.cpp). Programs only prebuilt are not among them (a record does not grow
  // with what a session never drew).
  std::vector<std::string> usedKeys() const;
  size_t builtCount() const { return programs_.size(); }
  // Builds the program of `key` unless it is built; true when it is. False for a malformed key or
  // one whose files no longer build (a stale record): nothing is kept, lastError() unchanged.
  bool prebuild(const std::string& key);

  // Rebuilds programs whose files changed. Returns true when anything was
  // rebuilt successfully. Errors go to lastError().
  bool reloadChanged();
  // "" when the last build or reload succeeded.
  const std::string& lastError() const { return lastError_; }
  const ShaderSources& sources() const { return sources_; }

private:
  bool build(const ProgramDesc& desc, ShaderProgram& out, std::string& error);
  ShaderSources sources_;
  std::unordered_map<std::string, std::pair<ProgramDesc, std::unique_ptr<ShaderProgram>>> programs_;
  std::string lastError_;
  std::unordered_map<std::string, uint64_t> firstUse_;  // by key: the sequence number of its first get()
};

// A program record: usedKeys() written one key a line (writeProgramRecord, atomically), the
// editor's at exit and `eyetooth warm --program-record`'s; read back for ShaderLibrary::prebuild.
// readProgramRecords: the keys of the files at `paths` in order, each once, at most `max`; blank
// lines and lines of 1000 characters or more left out; a missing file, one that is not a regular
// file or one over kMaxProgramRecordBytes: nothing.
inline constexpr size_t kMaxProgramRecordBytes = size_t(1) << 20;
std::vector<std::string> readProgramRecords(const std::vector<std::string>& paths, size_t max);
// Throws what writeFileAtomically throws.
void writeProgramRecord(const std::string& path, const std::vector<std::string>& keys, size_t max);

}  // namespace eyetooth
