#include "render/gl/shader_source.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

namespace fs = std::filesystem;

namespace eyetooth {

ShaderSources::ShaderSources(std::string dir) : dir_(std::move(dir)) {
  if (!dir_.empty() && !fs::is_directory(dir_)) dir_.clear();
}

ShaderSources ShaderSources::fromEnvironment() {
  if (const char* env = std::getenv("EYETOOTH_SHADER_DIR")) return ShaderSources(env);
#ifdef EYETOOTH_SOURCE_SHADER_DIR
  return ShaderSources(EYETOOTH_SOURCE_SHADER_DIR);
#else
  return ShaderSources("");
#endif
}

std::optional<std::string> ShaderSources::read(const std::string& rel) const {
  if (!dir_.empty()) {
    std::ifstream in(fs::path(dir_) / rel, std::ios::binary);
    if (in) {
      std::ostringstream s;
      s << in.rdbuf();
      return s.str();
    }
  }
  for (size_t i = 0; i < kEmbeddedShaderCount; ++i)
    if (kEmbeddedShaders[i].path == rel) return std::string(kEmbeddedShaders[i].source);
  return std::nullopt;
}

int64_t ShaderSources::stamp(const std::string& rel) const {
  if (dir_.empty()) return 0;
  std::error_code ec;
  auto t = fs::last_write_time(fs::path(dir_) / rel, ec);
  if (ec) return 0;
  return int64_t(t.time_since_epoch().count());
}

namespace {

bool expand(const std::string& name, const std::string& text, const ReadFn& read, int depth,
            std::set<std::string>& seen, ResolvedSource& out) {
  if (depth > 32) {
    out.error = name + ":1: #include nested deeper than 32";
    return false;
  }
  const int fileId = int(out.files.size());
  out.files.push_back(name);
  // The top-level text starts with #version, which must stay the first line.
  if (depth > 0) out.text += "#line 1 " + std::to_string(fileId) + "\n";
  static const std::regex includeRe(R"(^\s*#\s*include\s+"([^"]+)\"\s*$)");
  std::istringstream in(text);
  std::string line;
  int lineNo = 0;
  bool resume = false;
  while (std::getline(in, line)) {
    ++lineNo;
    std::smatch m;
    if (std::regex_match(line, m, includeRe)) {
      const std::string inc = m[1];
      if (!seen.count(inc)) {
        seen.insert(inc);
        auto body = read(inc);
        if (!body) {
          out.error = name + ":" + std::to_string(lineNo) + ": cannot find #include \"" + inc + "\"";
          return false;
        }
        if (!expand(inc, *body, read, depth + 1, seen, out)) return false;
      }
      // The include line itself emits no line: restore this file's numbering before its
      // next line (not at the end of the text, or errors found at the end of the unit
      // would be reported here).
      resume = true;
      continue;
    }
    if (resume) out.text += "#line " + std::to_string(lineNo) + " " + std::to_string(fileId) + "\n";
    resume = false;
    out.text += line + "\n";
  }
  return true;
}

}  // namespace

ResolvedSource resolveIncludes(const std::string& name, const std::string& text, const ReadFn& read) {
  ResolvedSource out;
  std::set<std::string> seen;
  if (!expand(name, text, read, 0, seen, out)) out.text.clear();
  return out;
}

std::string mapCompilerLog(const std::string& log, const std::vector<std::string>& files) {
  static const std::regex mesa(R"(^(\d+):(\d+)\(\d+\):\s*(.*)$)");
  static const std::regex nvidia(R"(^(\d+)\((\d+)\)\s*:\s*(.*)$)");
  std::istringstream in(log);
  std::string line, out;
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_match(line, m, mesa) || std::regex_match(line, m, nvidia)) {
      size_t f = std::stoul(m[1]);
      std::string file = f < files.size() ? files[f] : ("<source " + m[1].str() + ">");
      out += file + ":" + m[2].str() + ": " + m[3].str() + "\n";
    } else if (!line.empty()) {
      out += line + "\n";
    }
  }
  return out;
}

}  // namespace eyetooth
