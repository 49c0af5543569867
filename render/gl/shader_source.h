// Where shader text comes from and how #include is resolved. OpenGL has no
// #include: resolveIncludes() splices files and emits `#line L F` so compiler
// messages map back to file F's line L (see mapCompilerLog).
#pragma once
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace eyetooth {

struct EmbeddedShader {
  std::string_view path;    // relative to shaders/, e.g. "surface.frag"
  std::string_view source;
};
extern const EmbeddedShader kEmbeddedShaders[];
extern const size_t kEmbeddedShaderCount;

// Shader files from a directory on disk (development: hot reload) or, when the
// directory is empty or missing, from the copies embedded in the binary.
class ShaderSources {
public:
  // `dir` empty: embedded only. Default: $EYETOOTH_SHADER_DIR, else the
  // source tree's shaders/ when it exists, else embedded.
  explicit ShaderSources(std::string dir);
  static ShaderSources fromEnvironment();

  std::optional<std::string> read(const std::string& relPath) const;
  // Modification stamp (0 for embedded files); changes when the file changes.
  int64_t stamp(const std::string& relPath) const;
  const std::string& dir() const { return dir_; }

private:
  std::string dir_;
};

using ReadFn = std::function<std::optional<std::string>(const std::string&)>;

struct ResolvedSource {
  std::string text;                 // ready for glShaderSource
  std::vector<std::string> files;   // files[F] is the name of #line file number F
  std::string error;                // "file:line: message" when resolution failed
};

// Expands `#include "name"` (relative to shaders/, each file once: a second
// include of the same file is skipped, so headers need no guards) in `text`,
// whose name is `name`. Nesting deeper than 32 is an error.
ResolvedSource resolveIncludes(const std::string& name, const std::string& text, const ReadFn& read);

// Rewrites driver messages like "0:12(5): error: ..." (Mesa) or "0(12) : error"
// (NVIDIA) into "file.frag:12: error: ..." using `files`.
std::string mapCompilerLog(const std::string& log, const std::vector<std::string>& files);

}  // namespace eyetooth
