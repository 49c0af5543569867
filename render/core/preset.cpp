#include "render/core/preset.h"

#include "render/core/json_path.h"

#include <charconv>
#include <cctype>
#include <cstdio>
#include <map>
#include <cmath>
#include <limits>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "render/core/atomic_file.h"
#include "render/core/shading_models.h"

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

}  // namespace

std::string presetKeyText(const std::string& key) {
  bool plain = !key.empty();
  for (unsigned char c : key) plain &= std::isalnum(c) || c == '_' || c == '-' || c >= 0x80;
  if (plain) return key;
  // JSON-escaped and quoted: control characters (NUL, newline) never reach a message raw,
  // where they cut a line or the whole report short.
  return json(key).dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string presetChildPath(const std::string& parent, const std::string& key) {
  return (parent.empty() ? std::string() : parent + ".") + presetKeyText(key);
}

namespace {

// Keys given twice in one object (nlohmann silently keeps the last). A scan of the text so
// that both places can be named by line; keys are compared decoded ("a" == "\u0061").
std::vector<PresetProblem> duplicateKeys(const std::string& text) {
  struct Level {
    bool object;
    std::string path;
    std::map<std::string, int> keys;  // decoded key -> line of its first use
    int index = 0;
  };
  std::vector<Level> stack;
  std::vector<PresetProblem> problems;
  std::string lastKey;
  int line = 1;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') ++line;
    if (c == '"') {
      const size_t start = i;
      for (++i; i < text.size() && text[i] != '"'; ++i)
        if (text[i] == '\\') ++i;
      if (stack.empty() || !stack.back().object) continue;
      size_t j = i + 1;
      while (j < text.size() && std::isspace((unsigned char)text[j])) ++j;
      if (j >= text.size() || text[j] != ':') continue;  // a value, not a key
      std::string key;
      try {
        key = json::parse(text.substr(start, i - start + 1)).get<std::string>();
      } catch (const json::exception&) {
        continue;  // the parser reports it
      }
      Level& l = stack.back();
      if (auto it = l.keys.find(key); it != l.keys.end())
        problems.push_back({presetChildPath(l.path, key), "duplicate key: given on line " + std::to_string(it->second) +
                                                              " and again on line " + std::to_string(line) +
                                                              " (a preset names each key once)"});
      else
        l.keys[key] = line;
      lastKey = key;
    } else if (c == '{' || c == '[') {
      std::string path;
      if (!stack.empty())
        path = stack.back().object ? presetChildPath(stack.back().path, lastKey)
                                   : stack.back().path + "[" + std::to_string(stack.back().index) + "]";
      stack.push_back({c == '{', path, {}, 0});
    } else if (c == '}' || c == ']') {
      if (!stack.empty()) stack.pop_back();
    } else if (c == ',' && !stack.empty() && !stack.back().object) {
      ++stack.back().index;
    }
  }
  return problems;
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

// A limit of the table (a float) as its shortest decimal: 0.05, not 0.0500000007.
std::string shortestText(double x) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, float(x));
  return std::string(buf, r.ptr);
}

// A JSON number as the user wrote it (integers exactly, others in shortest form), for messages.
std::string typedNumber(const json& j) { return j.dump(); }

// A number within [lo, hi], compared as a double before the float conversion (one out of
// float's range is undefined behaviour); the message shows the value as given.
bool readNumber(const json& j, float& out, std::string& err, double lo = -3.0e38, double hi = 3.0e38) {
  if (!j.is_number()) { err = std::string("expected a number, got ") + jsonTypeName(j); return false; }
  const double d = j.get<double>();
  if (!std::isfinite(d)) { err = "value is too large to be a number"; return false; }  // 1e999
  if (!(d >= lo && d <= hi)) {
    err = "value " + typedNumber(j) + " is out of range [" + shortestText(lo) + ", " + shortestText(hi) + "]";
    return false;
  }
  out = float(d);
  return true;
}

std::string readValue(P id, const json& j, ParamValue& v) {
  const ParamDesc& d = paramDesc(id);
  std::string err;
  switch (d.type) {
    case ParamType::Float:
      if (!readNumber(j, v.v.x, err, d.min, d.max)) return err;
      break;
    case ParamType::Int: {
      if (j.is_number_float() && j.get<double>() != std::floor(j.get<double>()))
        return "expected an integer, got " + typedNumber(j);
      float x;
      if (!readNumber(j, x, err, d.min, d.max)) return err;
      v.i = int(x);  // within [min, max], which are ints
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
        if (!readNumber(j[k], v.v[k], err, d.min, d.max)) return "[" + std::to_string(k) + "] " + err;
      break;
    case ParamType::Curve:
      if (!j.is_array()) return std::string("expected an array of [x, y] points, got ") + jsonTypeName(j);
      if (j.size() > 64) return "a curve has at most 64 control points, got " + std::to_string(j.size());
      v.curve.clear();
      for (size_t k = 0; k < j.size(); ++k) {
        const json& p = j[k];
        glm::vec2 c;
        if (!p.is_array() || p.size() != 2) return "[" + std::to_string(k) + "] expected [x, y]";
        if (!readNumber(p[0], c.x, err, 0.0, 1.0) || !readNumber(p[1], c.y, err, 0.0, 1.0))
          return "[" + std::to_string(k) + "] " + err;
        v.curve.push_back(c);
      }
      break;
    case ParamType::Path:
      // A plain string, or {"bytes": hex} for a path that is not UTF-8 (render/core/json_path.h).
      if (!pathFromJson(j, v.path)) {
        if (j.is_object()) return "expected a string or {\"bytes\": \"<hex>\"}";
        return std::string("expected a string, got ") + jsonTypeName(j);
      }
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
    case ParamType::Path: return jsonFromPath<json>(v.path);
  }
  return nullptr;
}


// A --set number: parseDecimal's syntax (no hex: "0x1" was read as 1), within float range.
bool parseFloatText(const std::string& text, float& out) {
  double d;
  if (!parseDecimal(text, d) || !(std::fabs(d) <= double(std::numeric_limits<float>::max()))) return false;
  out = float(d);
  return true;
}

// "blendshapes": {"name": weight, ...}
void readBlendshapes(const json& j, Look& look, std::vector<PresetProblem>& problems) {
  if (!j.is_object()) {
    problems.push_back({"blendshapes", std::string("expected an object of name: weight, got ") + jsonTypeName(j)});
    return;
  }
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string path = presetChildPath("blendshapes", it.key());
    if (it.key().empty()) { problems.push_back({path, "empty blendshape name"}); continue; }
    float w;
    std::string err;
    if (!readNumber(it.value(), w, err, kMinBlendshapeWeight, kMaxBlendshapeWeight)) {
      problems.push_back({path, err});
      continue;
    }
    look.blendshapes[it.key()] = w;
  }
}

// Every texture slot name of any shading model.
std::vector<std::string> allTextureSlots() {
  std::vector<std::string> s;
  for (const auto& m : shadingModels())
    for (const auto& t : m.slots)
      if (std::find(s.begin(), s.end(), t.name) == s.end()) s.push_back(t.name);
  return s;
}

std::string checkModelName(const std::string& model) {
  if (findShadingModel(model)) return "";
  std::string msg = "unknown shading model '" + model + "'";
  if (auto s = suggestName(model, shadingModelNames()); !s.empty()) msg += " (did you mean '" + s + "'?)";
  return msg;
}

std::string checkSlotName(const std::string& slot) {
  const auto slots = allTextureSlots();
  if (std::find(slots.begin(), slots.end(), slot) != slots.end()) return "";
  std::string msg = "unknown texture slot '" + slot + "'";
  if (auto s = suggestName(slot, slots); !s.empty()) msg += " (did you mean '" + s + "'?)";
  return msg;
}

// "parts": {"part name": {"model": "skin", "visible": true, "textures": {"albedo": "face.png"}}}
void readParts(const json& j, Look& look, std::vector<PresetProblem>& problems) {
  if (!j.is_object()) {
    problems.push_back({"parts", std::string("expected an object of part name: settings, got ") + jsonTypeName(j)});
    return;
  }
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string base = presetChildPath("parts", it.key());
    if (it.key().empty()) { problems.push_back({base, "empty part name"}); continue; }
    if (!it.value().is_object()) {
      problems.push_back({base, std::string("expected an object, got ") + jsonTypeName(it.value())});
      continue;
    }
    PartOverride o;
    bool ok = true;
    for (auto f = it.value().begin(); f != it.value().end(); ++f) {
      const std::string path = presetChildPath(base, f.key());
      if (f.key() == "model") {
        if (!f.value().is_string()) { problems.push_back({path, "expected a string"}); ok = false; continue; }
        o.model = f.value().get<std::string>();
        if (auto e = checkModelName(o.model); !e.empty()) { problems.push_back({path, e}); ok = false; }
      } else if (f.key() == "visible") {
        if (!f.value().is_boolean()) { problems.push_back({path, "expected true or false"}); ok = false; continue; }
        o.visible = f.value().get<bool>() ? 1 : 0;
      } else if (f.key() == "textures") {
        if (!f.value().is_object()) { problems.push_back({path, "expected an object of slot: file"}); ok = false; continue; }
        for (auto t = f.value().begin(); t != f.value().end(); ++t) {
          const std::string tp = presetChildPath(path, t.key());
          if (auto e = checkSlotName(t.key()); !e.empty()) { problems.push_back({tp, e}); ok = false; continue; }
          std::string file;
          if (!pathFromJson(t.value(), file)) { problems.push_back({tp, "expected a file name"}); ok = false; continue; }
          o.textures[t.key()] = file;
        }
      } else {
        std::string msg = "unknown key";
        if (auto s = suggestName(f.key(), {"model", "visible", "textures"}); !s.empty())
          msg += " (did you mean '" + s + "'?)";
        problems.push_back({path, msg});
        ok = false;
      }
    }
    if (ok) look.parts[it.key()] = o;
  }
}

// Part and blendshape names are JSON keys in a preset, which hold UTF-8 only: serializePreset
// would write another name (U+FFFD for the bad bytes), and two such names the same one, so
// the saved preset would not load (duplicate key; found by tests/fuzz/fuzz_set).
constexpr const char* kNotUtf8 = "the name is not valid UTF-8 (a preset could not hold it)";

// --set blendshapes.NAME=w | parts.NAME.model=m | parts.NAME.visible=b | parts.NAME.textures.SLOT=file
std::string applyMeshOverride(const std::string& name, const std::string& value, Look& look) {
  if (name.rfind("blendshapes.", 0) == 0) {
    const std::string shape = name.substr(12);
    if (shape.empty()) return "--set " + name + ": empty blendshape name";
    if (!isValidUtf8(shape)) return "--set " + utf8Lossy(name) + ": " + kNotUtf8;
    float w;
    if (!parseFloatText(value, w)) return "--set " + name + ": expected a number, got '" + value + "'";
    if (w < kMinBlendshapeWeight || w > kMaxBlendshapeWeight) return "--set " + name + ": weight out of range [-1, 2]";
    look.blendshapes[shape] = w;
    return "";
  }
  const std::string rest = name.substr(6);  // after "parts."
  // The part's overrides so far, copied: a refused --set leaves look.parts as it was.
  auto current = [&](const std::string& part) {
    const auto it = look.parts.find(part);
    return it == look.parts.end() ? PartOverride() : it->second;
  };
  PartOverride o;
  std::string part;
  if (const auto t = rest.rfind(".textures."); t != std::string::npos) {
    part = rest.substr(0, t);
    // A preset refuses an empty part name, so --set does too (its look could not be saved and loaded).
    if (part.empty()) return "--set " + name + ": empty part name";
    const std::string slot = rest.substr(t + 10);
    if (auto e = checkSlotName(slot); !e.empty()) return "--set " + name + ": " + e;
    o = current(part);
    o.textures[slot] = value;
  } else {
    const auto dot = rest.rfind('.');
    if (dot == std::string::npos || dot == 0)
      return "--set " + name + ": expected parts.NAME.model, parts.NAME.visible or parts.NAME.textures.SLOT";
    part = rest.substr(0, dot);
    const std::string field = rest.substr(dot + 1);
    o = current(part);
    if (field == "model") {
      if (auto e = checkModelName(value); !e.empty()) return "--set " + name + ": " + e;
      o.model = value;
    } else if (field == "visible") {
      if (value != "true" && value != "false") return "--set " + name + ": expected true or false";
      o.visible = value == "true";
    } else {
      return "--set " + name + ": unknown part setting '" + field + "' (model, visible, textures.SLOT)";
    }
  }
  if (!isValidUtf8(part)) return "--set " + utf8Lossy(name) + ": " + kNotUtf8;
  look.parts[part] = o;
  return "";
}

}  // namespace

std::vector<PresetProblem> parsePreset(const std::string& text, Look& out) {
  std::vector<PresetProblem> problems;
  if (text.size() > kMaxPresetBytes)
    return {{"<root>", "preset is " + std::to_string(text.size()) + " bytes, over the limit of 4 MiB"}};
  if (nestingDepth(text) > kMaxDepth) return {{"<root>", "JSON nested deeper than " + std::to_string(kMaxDepth) + " levels"}};
  problems = duplicateKeys(text);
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
    // Compared without a cast to long long: 2^64-1 arrives as unsigned and once wrapped to -1.
    if (!v.is_number_integer()) problems.push_back({"version", "expected an integer, got " + (v.is_number() ? typedNumber(v) : std::string(jsonTypeName(v)))});
    else if (v.is_number_unsigned() ? v.get<unsigned long long>() > (unsigned long long)kPresetVersion
                                    : v.get<long long>() > kPresetVersion)
      return {{"version", "preset version " + typedNumber(v) + " is newer than this eyetooth supports (" +
                              std::to_string(kPresetVersion) + "): upgrade eyetooth"}};
    else if (v.get<long long>() < 1) problems.push_back({"version", "expected a version >= 1, got " + typedNumber(v)});
  }

  Look look;
  look.baseDir = out.baseDir;
  auto groups = paramGroups();
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string& g = it.key();
    if (g == "format" || g == "version") continue;
    if (g == "description") {
      if (it.value().is_string()) look.description = it.value().get<std::string>();
      else problems.push_back({g, std::string("expected a string, got ") + jsonTypeName(it.value())});
      continue;
    }
    if (g == "blendshapes") { readBlendshapes(it.value(), look, problems); continue; }
    if (g == "parts") { readParts(it.value(), look, problems); continue; }
    if (std::find(groups.begin(), groups.end(), g) == groups.end()) {
      groups.push_back("blendshapes");
      groups.push_back("parts");
      groups.push_back("description");
      std::string msg = g.empty() ? "empty key" : "unknown key";
      if (auto s = suggestName(g, groups); !s.empty()) msg += " (did you mean '" + s + "'?)";
      problems.push_back({presetKeyText(g), msg});
      continue;
    }
    if (!it.value().is_object()) {
      problems.push_back({presetKeyText(g), std::string("expected an object, got ") + jsonTypeName(it.value())});
      continue;
    }
    for (auto f = it.value().begin(); f != it.value().end(); ++f) {
      const std::string name = g + "." + f.key();
      const std::string shown = presetChildPath(g, f.key());
      auto id = findParam(name);
      if (!id) {
        std::string msg = f.key().empty() ? "empty key" : "unknown key";
        if (auto s = suggestParam(name); !s.empty()) msg += " (did you mean '" + s + "'?)";
        problems.push_back({shown, msg});
        continue;
      }
      ParamValue v = paramDesc(*id).def;
      if (auto e = readValue(*id, f.value(), v); !e.empty()) problems.push_back({shown, e});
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
  if (!look.description.empty()) root["description"] = look.description;
  const auto& t = paramTable();
  for (size_t i = 0; i < t.size(); ++i) root[t[i].group][t[i].field] = writeValue(P(i), look[P(i)]);
  // Per-mesh sections, only when used (a look without them round-trips to the same text as before).
  if (!look.blendshapes.empty()) {
    json& b = root["blendshapes"];
    b = json::object();
    for (const auto& [name, w] : look.blendshapes) b[name] = shortestDouble(w);
  }
  if (!look.parts.empty()) {
    json& ps = root["parts"];
    ps = json::object();
    for (const auto& [name, o] : look.parts) {
      json& j = ps[name];
      j = json::object();
      if (!o.model.empty()) j["model"] = o.model;
      if (o.visible >= 0) j["visible"] = o.visible != 0;
      if (!o.textures.empty()) {
        j["textures"] = json::object();
        for (const auto& [slot, file] : o.textures) j["textures"][slot] = jsonFromPath<json>(file);
      }
    }
  }
  // Paths are stored losslessly above; names from a mesh (parts, blendshapes) or a description
  // that are not UTF-8 are written with U+FFFD rather than failing the save.
  return root.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

void loadPresetFile(const std::string& path, Look& out) {
  std::string text;
  try {
    text = readFile(path, kMaxPresetBytes);
  } catch (const std::exception& e) {  // "'file': why" -> "file: <root>: why", like every problem
    std::string why = e.what();
    const std::string quoted = "'" + path + "'";
    if (why.rfind(quoted, 0) == 0) why = why.substr(quoted.size());
    if (why.rfind(": ", 0) == 0) why = why.substr(2);
    else if (why.rfind(" ", 0) == 0) why = why.substr(1);
    throw std::runtime_error(PresetProblem{"<root>", why}.str(path));
  }
  Look parsed = out;
  std::error_code ec;
  const std::filesystem::path abs = std::filesystem::absolute(path, ec);
  parsed.baseDir = ec ? std::string() : abs.parent_path().string();
  auto problems = parsePreset(text, parsed);
  if (problems.empty()) {
    out = parsed;
    return;
  }
  std::string msg;
  for (auto& p : problems) msg += (msg.empty() ? "" : "\n") + p.str(path);
  throw std::runtime_error(msg);
}

namespace {

// `path` (relative to `from`, or absolute) as seen from `to`.
std::string rebasePath(const std::string& path, const std::string& from, const std::string& to) {
  namespace fs = std::filesystem;
  if (path.empty() || fs::path(path).is_absolute()) return path;
  std::error_code ec;
  const fs::path abs = fs::absolute(from.empty() ? fs::path(path) : fs::path(from) / path, ec).lexically_normal();
  if (ec) return path;
  if (to.empty()) return abs.string();
  const fs::path rel = abs.lexically_relative(fs::absolute(to, ec).lexically_normal());
  return rel.empty() || ec ? abs.string() : rel.string();
}

}  // namespace

Look rebaseLookPaths(const Look& look, const std::string& dir) {
  Look out = look;
  out.baseDir = dir;
  if (look.baseDir == dir) return out;
  const auto& t = paramTable();
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i].type == ParamType::Path) out[P(i)].path = rebasePath(look[P(i)].path, look.baseDir, dir);
  for (auto& [name, o] : out.parts)
    for (auto& [slot, file] : o.textures) file = rebasePath(file, look.baseDir, dir);
  return out;
}

void absolutizeOverridePaths(const std::vector<std::string>& assignments, Look& look) {
  namespace fs = std::filesystem;
  auto absolute = [](std::string& p) {
    std::error_code ec;
    if (p.empty() || fs::path(p).is_absolute()) return;
    const fs::path a = fs::absolute(p, ec);
    if (!ec) p = a.lexically_normal().string();
  };
  for (const std::string& a : assignments) {
    const std::string name = a.substr(0, a.find('='));
    if (auto id = findParam(name); id && paramDesc(*id).type == ParamType::Path) {
      absolute(look[*id].path);
    } else if (name.rfind("parts.", 0) == 0) {
      const auto t = name.rfind(".textures.");
      if (t == std::string::npos || t <= 6) continue;
      auto it = look.parts.find(name.substr(6, t - 6));
      if (it == look.parts.end()) continue;
      auto tex = it->second.textures.find(name.substr(t + 10));
      if (tex != it->second.textures.end()) absolute(tex->second);
    }
  }
}

void savePresetFile(const std::string& path, const Look& look) {
  std::error_code ec;
  const std::filesystem::path abs = std::filesystem::absolute(path, ec);
  const Look stored = ec ? look : rebaseLookPaths(look, abs.parent_path().string());
  writeFileAtomically(path, serializePreset(stored));
}

std::string applyOverride(const std::string& assignment, Look& look) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos) return "--set '" + assignment + "': expected name=value";
  const std::string name = assignment.substr(0, eq);
  if (name.rfind("blendshapes.", 0) == 0 || name.rfind("parts.", 0) == 0)
    return applyMeshOverride(name, assignment.substr(eq + 1), look);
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
