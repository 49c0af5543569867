#include "render/core/preset.h"

#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>

#include "render/core/atomic_file.h"

namespace eyetooth {

using json = nlohmann::ordered_json;

std::string PresetProblem::str(const std::string& file) const { return file + ": " + path + ": " + message; }

namespace {

constexpr int kMaxDepth = 16;          // presets are two levels deep; deeper input is refused before parsing
constexpr size_t kMaxPresetBytes = 4u << 20;

// Nesting depth of JSON text, counted without parsing (nlohmann's parser recurses).
int nestingDepth(const std::string& text) {
  int depth = 0, maxDepth = 0;
  bool inString = false, escape = false;
  for (char c : text) {
    if (inString) {
      if (escape) escape = false;
      else if (c == '\\') escape = true;
      else if (c == '"') inString = false;
      continue;
    }
    if (c == '"') inString = true;
    else if (c == '{' || c == '[') maxDepth = std::max(maxDepth, ++depth);
    else if (c == '}' || c == ']') --depth;
  }
  return maxDepth;
}

// The float as the shortest decimal that reads back as the same float, as a double.
double shortestDouble(float x) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::strtod(std::string(buf, r.ptr).c_str(), nullptr);
}

const char* jsonTypeName(const json& j) {
  switch (j.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::string: return "a string";
    case json::value_t::array: return "an array";
    case json::value_t::object: return "an object";
    case json::value_t::discarded: return "invalid";
    default: return "a number";
  }
}

bool readNumber(const json& j, float& out, std::string& err) {
  if (!j.is_number()) { err = std::string("expected a number, got ") + jsonTypeName(j); return false; }
  const double d = j.get<double>();
  if (!std::isfinite(d) || std::abs(d) > 3.0e38) { err = "is not a finite number"; return false; }
  out = float(d);
  return true;
}

std::string readValue(P id, const json& j, ParamValue& v) {
  const ParamDesc& d = paramDesc(id);
  std::string err;
  switch (d.type) {
    case ParamType::Float:
      if (!readNumber(j, v.v.x, err)) return err;
      break;
    case ParamType::Int: {
      float x;
      if (!readNumber(j, x, err)) return err;
      if (x != std::floor(x)) return "expected an integer";
      v.i = int(x);
      break;
    }
    case ParamType::Bool:
      if (!j.is_boolean()) return std::string("expected true or false, got ") + jsonTypeName(j);
      v.i = j.get<bool>() ? 1 : 0;
      break;
    case ParamType::Enum: {
      if (!j.is_string()) return std::string("expected a string, got ") + jsonTypeName(j);
      return parseParamValue(id, j.get<std::string>(), v);
    }
    case ParamType::Color:
    case ParamType::Vec3:
      if (!j.is_array() || j.size() != 3) return "expected an array of 3 numbers";
      for (int k = 0; k < 3; ++k)
        if (!readNumber(j[k], v.v[k], err)) return "[" + std::to_string(k) + "] " + err;
      break;
    case ParamType::Curve:
      if (!j.is_array()) return std::string("expected an array of [x, y] points, got ") + jsonTypeName(j);
      if (j.size() > 64) return "a curve has at most 64 control points, got " + std::to_string(j.size());
      v.curve.clear();
      for (size_t k = 0; k < j.size(); ++k) {
        const json& p = j[k];
        glm::vec2 c;
        if (!p.is_array() || p.size() != 2) return "[" + std::to_string(k) + "] expected [x, y]";
        if (!readNumber(p[0], c.x, err) || !readNumber(p[1], c.y, err)) return "[" + std::to_string(k) + "] " + err;
        v.curve.push_back(c);
      }
      break;
    case ParamType::Path:
      if (!j.is_string()) return std::string("expected a string, got ") + jsonTypeName(j);
      v.path = j.get<std::string>();
      break;
  }
  return validateParamValue(id, v);
}

json writeValue(P id, const ParamValue& v) {
  const ParamDesc& d = paramDesc(id);
  switch (d.type) {
    case ParamType::Float: return shortestDouble(v.v.x);
    case ParamType::Int: return v.i;
    case ParamType::Bool: return v.i != 0;
    case ParamType::Enum: return d.options.at(size_t(v.i));
    case ParamType::Color:
    case ParamType::Vec3: return json::array({shortestDouble(v.v.x), shortestDouble(v.v.y), shortestDouble(v.v.z)});
    case ParamType::Curve: {
      json a = json::array();
      for (auto& p : v.curve) a.push_back(json::array({shortestDouble(p.x), shortestDouble(p.y)}));
      return a;
    }
    case ParamType::Path: return v.path;
  }
  return nullptr;
}

}  // namespace

std::vector<PresetProblem> parsePreset(const std::string& text, Look& out) {
  std::vector<PresetProblem> problems;
  if (text.size() > kMaxPresetBytes) return {{"<root>", "preset is larger than 4 MiB"}};
  if (nestingDepth(text) > kMaxDepth) return {{"<root>", "JSON nested deeper than " + std::to_string(kMaxDepth) + " levels"}};
  json root;
  try {
    root = json::parse(text);
  } catch (const json::exception& e) {
    std::string what = e.what();
    // "[json.exception.parse_error.101] parse error at line 3, column 5: ..." -> keep the part after the tag
    if (auto p = what.find("] "); p != std::string::npos) what = what.substr(p + 2);
    return {{"<root>", "invalid JSON: " + what}};
  }
  if (!root.is_object()) return {{"<root>", std::string("expected a JSON object, got ") + jsonTypeName(root)}};

  if (root.contains("format") && root["format"] != kPresetFormat)
    problems.push_back({"format", std::string("expected \"") + kPresetFormat + "\""});
  if (root.contains("version")) {
    const json& v = root["version"];
    if (!v.is_number_integer()) problems.push_back({"version", "expected an integer"});
    else if (v.get<long long>() > kPresetVersion)
      return {{"version", "preset version " + std::to_string(v.get<long long>()) +
                              " is newer than this eyetooth supports (" + std::to_string(kPresetVersion) +
                              "): upgrade eyetooth"}};
    else if (v.get<long long>() < 1) problems.push_back({"version", "expected a version >= 1"});
  }

  Look look;
  const auto groups = paramGroups();
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string& g = it.key();
    if (g == "format" || g == "version") continue;
    if (std::find(groups.begin(), groups.end(), g) == groups.end()) {
      std::string msg = "unknown key";
      if (auto s = suggestName(g, groups); !s.empty()) msg += " (did you mean '" + s + "'?)";
      problems.push_back({g, msg});
      continue;
    }
    if (!it.value().is_object()) {
      problems.push_back({g, std::string("expected an object, got ") + jsonTypeName(it.value())});
      continue;
    }
    for (auto f = it.value().begin(); f != it.value().end(); ++f) {
      const std::string name = g + "." + f.key();
      auto id = findParam(name);
      if (!id) {
        std::string msg = "unknown key";
        if (auto s = suggestParam(name); !s.empty()) msg += " (did you mean '" + s + "'?)";
        problems.push_back({name, msg});
        continue;
      }
      ParamValue v = paramDesc(*id).def;
      if (auto e = readValue(*id, f.value(), v); !e.empty()) problems.push_back({name, e});
      else look[*id] = v;
    }
  }
  if (problems.empty()) out = look;
  return problems;
}

std::string serializePreset(const Look& look) {
  json root;
  root["format"] = kPresetFormat;
  root["version"] = kPresetVersion;
  const auto& t = paramTable();
  for (size_t i = 0; i < t.size(); ++i) root[t[i].group][t[i].field] = writeValue(P(i), look[P(i)]);
  return root.dump(2) + "\n";
}

void loadPresetFile(const std::string& path, Look& out) {
  const std::string text = readFile(path, kMaxPresetBytes);
  auto problems = parsePreset(text, out);
  if (problems.empty()) return;
  std::string msg;
  for (auto& p : problems) msg += (msg.empty() ? "" : "\n") + p.str(path);
  throw std::runtime_error(msg);
}

void savePresetFile(const std::string& path, const Look& look) { writeFileAtomically(path, serializePreset(look)); }

std::string applyOverride(const std::string& assignment, Look& look) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos) return "--set '" + assignment + "': expected name=value";
  const std::string name = assignment.substr(0, eq);
  auto id = findParam(name);
  if (!id) {
    std::string msg = "--set: unknown parameter '" + name + "'";
    if (auto s = suggestParam(name); !s.empty()) msg += " (did you mean '" + s + "'?)";
    return msg;
  }
  ParamValue v;
  if (auto e = parseParamValue(*id, assignment.substr(eq + 1), v); !e.empty()) return "--set " + name + ": " + e;
  look[*id] = v;
  return "";
}

}  // namespace eyetooth
