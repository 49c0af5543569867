#include "render/gl/shader_program.h"

#include "render/core/shading_models.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>

#include "render/core/atomic_file.h"
#include "render/core/params.h"
#include "shaders/common_constants.h"

namespace eyetooth {

std::string ProgramDesc::key() const {
  std::string k = vert + "|" + frag;
  for (auto& d : defines) k += "|" + d;
  return k;
}

GLint ShaderProgram::uniform(const char* name) {
  auto it = uniforms_.find(name);
  if (it != uniforms_.end()) return it->second;
  GLint loc = glGetUniformLocation(id_, name);
  uniforms_.emplace(name, loc);
  return loc;
}

void ShaderProgram::uploadLook(const Look& look) {
  const auto& table = paramTable();
  if (lookLocations_.empty()) {
    lookLocations_.resize(table.size(), -1);
    for (size_t i = 0; i < table.size(); ++i) {
      std::string name = table[i].name;
      if (table[i].type == ParamType::Curve) name += "[0]";
      if (table[i].type != ParamType::Path) lookLocations_[i] = glGetUniformLocation(id_, name.c_str());
    }
  }
  for (size_t i = 0; i < table.size(); ++i) {
    const GLint loc = lookLocations_[i];
    if (loc < 0) continue;
    const ParamValue& v = look[P(i)];
    switch (table[i].type) {
      case ParamType::Float: glProgramUniform1f(id_, loc, v.v.x); break;
      case ParamType::Int:
      case ParamType::Bool:
      case ParamType::Enum: glProgramUniform1i(id_, loc, v.i); break;
      case ParamType::Color:
      case ParamType::Vec3: glProgramUniform3f(id_, loc, v.v.x, v.v.y, v.v.z); break;
      case ParamType::Curve: {
        float samples[ET_CURVE_SAMPLES];
        sampleCurve(v.curve, ET_CURVE_SAMPLES, samples);
        glProgramUniform1fv(id_, loc, ET_CURVE_SAMPLES, samples);
        break;
      }
      case ParamType::Path: break;
    }
  }
}

ShaderLibrary::ShaderLibrary(ShaderSources sources) : sources_(std::move(sources)) {}

ShaderLibrary::~ShaderLibrary() {
  for (auto& [k, p] : programs_)
    if (p.second->id_) glDeleteProgram(p.second->id_);
}

namespace {

GLuint compileStage(GLenum stage, const ResolvedSource& src, std::string& error) {
  GLuint s = glCreateShader(stage);
  const char* text = src.text.c_str();
  glShaderSource(s, 1, &text, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetShaderiv(s, GL_INFO_LOG_LENGTH, &len);
    std::string log(size_t(std::max(len, 1)), '\0');
    glGetShaderInfoLog(s, len, nullptr, log.data());
    error = mapCompilerLog(log.c_str(), src.files);
    glDeleteShader(s);
    return 0;
  }
  return s;
}

}  // namespace

bool ShaderLibrary::build(const ProgramDesc& desc, ShaderProgram& out, std::string& error) {
  std::string prelude = "#version 450 core\n";
  for (auto& d : desc.defines) prelude += "#define " + d + "\n";
  prelude += "#include \"common_constants.h\"\n" + lookGlslDeclarations() + shadingModelGlslDeclarations();

  std::vector<std::string> files;
  auto read = [&](const std::string& f) {
    auto s = sources_.read(f);
    if (s) files.push_back(f);
    return s;
  };
  GLuint stages[2] = {0, 0};
  const std::string names[2] = {desc.vert, desc.frag};
  const GLenum kinds[2] = {GL_VERTEX_SHADER, GL_FRAGMENT_SHADER};
  for (int k = 0; k < 2; ++k) {
    ResolvedSource src = resolveIncludes("<prelude>", prelude + "#include \"" + names[k] + "\"\n", read);
    if (!src.error.empty()) { error = src.error; break; }
    stages[k] = compileStage(kinds[k], src, error);
    if (!stages[k]) break;
  }
  if (!stages[0] || !stages[1]) {
    for (GLuint s : stages) if (s) glDeleteShader(s);
    return false;
  }
  GLuint prog = glCreateProgram();
  glAttachShader(prog, stages[0]);
  glAttachShader(prog, stages[1]);
  glLinkProgram(prog);
  glDeleteShader(stages[0]);
  glDeleteShader(stages[1]);
  GLint ok = 0;
  glGetProgramiv(prog, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetProgramiv(prog, GL_INFO_LOG_LENGTH, &len);
    std::string log(size_t(std::max(len, 1)), '\0');
    glGetProgramInfoLog(prog, len, nullptr, log.data());
    error = desc.vert + " + " + desc.frag + ": link failed: " + log.c_str();
    glDeleteProgram(prog);
    return false;
  }
  if (out.id_) glDeleteProgram(out.id_);
  out.id_ = prog;
  out.uniforms_.clear();
  out.lookLocations_.clear();
  out.files_ = files;
  out.stamps_.clear();
  for (auto& f : files) out.stamps_.push_back(sources_.stamp(f));
  return true;
}

ShaderProgram& ShaderLibrary::get(const ProgramDesc& desc) {
  const std::string key = desc.key();
  auto it = programs_.find(key);
  if (it != programs_.end()) {
    firstUse_.try_emplace(key, firstUse_.size() + 1);
    return *it->second.second;
  }
  auto prog = std::make_unique<ShaderProgram>();
  std::string error;
  if (!build(desc, *prog, error)) {
    lastError_ = error;
    throw std::runtime_error("shader build failed: " + error);
  }
  auto& slot = programs_[key];
  slot.first = desc;
  slot.second = std::move(prog);
  firstUse_.try_emplace(key, firstUse_.size() + 1);
  return *slot.second;
}

std::vector<std::string> ShaderLibrary::usedKeys() const {
  std::vector<std::pair<uint64_t, std::string>> used;
  for (const auto& [key, seq] : firstUse_) used.emplace_back(seq, key);
  std::sort(used.begin(), used.end());
  std::vector<std::string> keys;
  for (auto& [seq, key] : used) keys.push_back(std::move(key));
  return keys;
}

bool ShaderLibrary::prebuild(const std::string& key) {
  if (programs_.count(key)) return true;
  ProgramDesc desc;
  std::vector<std::string> fields;
  for (size_t start = 0;;) {
    const size_t bar = key.find('|', start);
    fields.push_back(key.substr(start, bar == std::string::npos ? std::string::npos : bar - start));
    if (bar == std::string::npos) break;
    start = bar + 1;
  }
  if (fields.size() < 2 || fields[0].empty() || fields[1].empty()) return false;
  desc.vert = fields[0];
  desc.frag = fields[1];
  desc.defines.assign(fields.begin() + 2, fields.end());
  if (desc.key() != key) return false;
  auto prog = std::make_unique<ShaderProgram>();
  std::string error;
  if (!build(desc, *prog, error)) return false;
  auto& slot = programs_[key];
  slot.first = desc;
  slot.second = std::move(prog);
  return true;
}

bool ShaderLibrary::reloadChanged() {
  bool rebuilt = false;
  for (auto& [key, entry] : programs_) {
    ShaderProgram& p = *entry.second;
    bool changed = false;
    for (size_t i = 0; i < p.files_.size(); ++i)
      if (sources_.stamp(p.files_[i]) != p.stamps_[i]) changed = true;
    if (!changed) continue;
    std::string error;
    if (build(entry.first, p, error)) {
      rebuilt = true;
      lastError_.clear();
    } else {
      lastError_ = error;
      // keep the old program, but remember the new stamps so we do not retry every frame
      for (size_t i = 0; i < p.files_.size(); ++i) p.stamps_[i] = sources_.stamp(p.files_[i]);
    }
  }
  return rebuilt;
}

std::vector<std::string> readProgramRecords(const std::vector<std::string>& paths, size_t max) {
  std::vector<std::string> keys;
  std::set<std::string> seen;
  for (const std::string& path : paths) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec) || std::filesystem::file_size(path, ec) > kMaxProgramRecordBytes ||
        ec)
      continue;
    std::ifstream in(path);
    std::string line;
    while (keys.size() < max && std::getline(in, line))
      if (!line.empty() && line.size() < 1000 && seen.insert(line).second) keys.push_back(line);
  }
  return keys;
}

void writeProgramRecord(const std::string& path, const std::vector<std::string>& keys, size_t max) {
  std::string text;
  for (size_t i = 0; i < keys.size() && i < max; ++i) text += keys[i] + "\n";
  writeFileAtomically(path, text.data(), text.size());
}

}  // namespace eyetooth
