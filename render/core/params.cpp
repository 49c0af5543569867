#include "render/core/params.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "render/core/environment.h"
#include "shaders/common_constants.h"

namespace eyetooth {
namespace {

std::vector<std::string> splitOptions(const char* s) {
  std::vector<std::string> out;
  std::string cur;
  for (const char* p = s; *p; ++p) {
    if (*p == '|') { out.push_back(cur); cur.clear(); }
    else cur += *p;
  }
  out.push_back(cur);
  return out;
}

[[maybe_unused]] Curve parseCurveLiteral(const char* s) {
  Curve c;
  std::istringstream in(s);
  std::string pt;
  while (std::getline(in, pt, ';')) {
    std::istringstream p(pt);
    float x, y;
    if (p >> x >> y) c.push_back({x, y});
  }
  return c;
}

ParamDesc row(const char* g, const char* f, ParamType t, const char* unit, const char* help) {
  ParamDesc d;
  d.group = g;
  d.field = f;
  d.name = std::string(g) + "." + f;
  d.type = t;
  d.unit = unit;
  d.help = help;
  return d;
}

std::vector<ParamDesc> buildTable() {
  std::vector<ParamDesc> t;
#define ET_FLOAT(g, f, dflt, lo, hi, unit, help) \
  { auto d = row(#g, #f, ParamType::Float, unit, help); d.def.v.x = float(dflt); d.min = float(lo); d.max = float(hi); t.push_back(d); }
#define ET_INT(g, f, dflt, lo, hi, unit, help) \
  { auto d = row(#g, #f, ParamType::Int, unit, help); d.def.i = dflt; d.min = float(lo); d.max = float(hi); t.push_back(d); }
#define ET_BOOL(g, f, dflt, help) \
  { auto d = row(#g, #f, ParamType::Bool, "", help); d.def.i = (dflt) ? 1 : 0; d.min = 0; d.max = 1; t.push_back(d); }
#define ET_ENUM(g, f, dflt, opts, help) \
  { auto d = row(#g, #f, ParamType::Enum, "", help); d.options = splitOptions(opts); d.def.i = dflt; d.min = 0; d.max = float(d.options.size() - 1); t.push_back(d); }
#define ET_COLOR(g, f, r, gg, b, help) \
  { auto d = row(#g, #f, ParamType::Color, "linear RGB", help); d.def.v = glm::vec3(r, gg, b); d.min = 0; d.max = 1000; t.push_back(d); }
#define ET_VEC3(g, f, x, y, z, lo, hi, unit, help) \
  { auto d = row(#g, #f, ParamType::Vec3, unit, help); d.def.v = glm::vec3(x, y, z); d.min = float(lo); d.max = float(hi); t.push_back(d); }
#define ET_CURVE(g, f, pts, help) \
  { auto d = row(#g, #f, ParamType::Curve, "", help); d.def.curve = parseCurveLiteral(pts); d.min = 0; d.max = 1; t.push_back(d); }
#define ET_PATH(g, f, dflt, help) \
  { auto d = row(#g, #f, ParamType::Path, "", help); d.def.path = dflt; t.push_back(d); }
#include "render/core/look_params.inc"
#undef ET_FLOAT
#undef ET_INT
#undef ET_BOOL
#undef ET_ENUM
#undef ET_COLOR
#undef ET_VEC3
#undef ET_CURVE
#undef ET_PATH
  return t;
}

// Optimal string alignment distance: insertions, deletions, substitutions and swaps of two
// neighbours ("fvo" -> "fov") cost 1 each. Past `limit` the exact value is not needed: limit + 1
// is returned once a whole row exceeds it (a row's minimum never decreases down the table).
size_t editDistance(std::string_view a, std::string_view b, size_t limit = SIZE_MAX) {
  std::vector<size_t> prev2(b.size() + 1), prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) cur[j] = std::min(cur[j], prev2[j - 2] + 1);
    }
    if (*std::min_element(cur.begin(), cur.end()) > limit) return limit + 1;
    prev2 = prev;
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string trim(std::string_view s) {
  size_t a = 0, b = s.size();
  while (a < b && std::isspace((unsigned char)s[a])) ++a;
  while (b > a && std::isspace((unsigned char)s[b - 1])) --b;
  return std::string(s.substr(a, b - a));
}


std::string fmtFloat(double x) {
  std::ostringstream o;
  o.precision(9);
  o << x;
  return o.str();
}

}  // namespace

// A decimal number as typed: [+-]digits[.digits][e[+-]digits]. No hex ("0x10" was read as
// 16), no "inf"/"nan", no trailing text. The value is a double; callers range-check it
// before converting to float or int (a conversion out of range is undefined behaviour).
bool parseDecimal(std::string_view text, double& out) {
  const std::string s = trim(text);
  if (s.empty() || s.size() > 64) return false;
  size_t i = s[0] == '+' || s[0] == '-' ? 1 : 0;
  bool digits = false;
  while (i < s.size() && std::isdigit((unsigned char)s[i])) ++i, digits = true;
  if (i < s.size() && s[i] == '.') {
    ++i;
    while (i < s.size() && std::isdigit((unsigned char)s[i])) ++i, digits = true;
  }
  if (!digits) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (i == s.size() || !std::isdigit((unsigned char)s[i])) return false;
    while (i < s.size() && std::isdigit((unsigned char)s[i])) ++i;
  }
  if (i != s.size()) return false;
  out = std::strtod(s.c_str(), nullptr);  // ±HUGE_VAL for 1e999: refused by the range check
  return true;
}

const LightParams kLightParams[4] = {
    {P::light0_enabled, P::light0_type, P::light0_color, P::light0_intensity, P::light0_position,
     P::light0_shadow, P::light0_softness},
    {P::light1_enabled, P::light1_type, P::light1_color, P::light1_intensity, P::light1_position,
     P::light1_shadow, P::light1_softness},
    {P::light2_enabled, P::light2_type, P::light2_color, P::light2_intensity, P::light2_position,
     P::light2_shadow, P::light2_softness},
    {P::light3_enabled, P::light3_type, P::light3_color, P::light3_intensity, P::light3_position,
     P::light3_shadow, P::light3_softness},
};
static_assert(sizeof(kLightParams) / sizeof(kLightParams[0]) == ET_MAX_LIGHTS, "one entry per light group");

const char* paramTypeName(ParamType t) {
  switch (t) {
    case ParamType::Float: return "float";
    case ParamType::Int: return "int";
    case ParamType::Bool: return "bool";
    case ParamType::Enum: return "enum";
    case ParamType::Color: return "colour";
    case ParamType::Vec3: return "vec3";
    case ParamType::Curve: return "curve";
    case ParamType::Path: return "path";
  }
  return "?";
}

const std::vector<ParamDesc>& paramTable() {
  static const std::vector<ParamDesc> table = buildTable();
  return table;
}

const ParamDesc& paramDesc(P id) { return paramTable()[size_t(id)]; }

std::optional<P> findParam(std::string_view name) {
  const auto& t = paramTable();
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i].name == name) return P(i);
  return std::nullopt;
}

namespace {

// Close enough to suggest: at most a third of the shorter name's letters differ (at least 1),
// and not every letter of `typed`. "xyz" is not one edit from "ao"; "fase" is from "face".
bool closeEnough(size_t dist, size_t typed, size_t candidate) {
  return dist <= std::max<size_t>(1, std::min(typed, candidate) / 3) && dist < typed;
}

// The edit distance where it can pass closeEnough(), else a value that cannot. A distance is at
// least the difference in length, so names that length alone rules out are skipped, and the
// table stops past the closeness limit: a preset key or --set name of megabytes was compared in
// full with every parameter (11 s for a 1 MB key, 41 s for a 4 MiB preset; tests/fuzz/).
size_t closeEnoughDistance(std::string_view typed, std::string_view candidate, size_t typedLen, size_t candLen) {
  const size_t limit = std::max<size_t>(1, std::min(typedLen, candLen) / 3);
  const size_t longer = std::max(typed.size(), candidate.size()), shorter = std::min(typed.size(), candidate.size());
  return longer - shorter > limit ? SIZE_MAX : editDistance(typed, candidate, limit);
}

}  // namespace

std::string suggestParam(std::string_view name) {
  std::string best;
  size_t bestD = SIZE_MAX;
  const std::string_view last = name.substr(name.rfind('.') == std::string_view::npos ? 0 : name.rfind('.') + 1);
  for (const auto& d : paramTable()) {
    // Within the right group only the field is judged: "camera.xyz" is not close to "camera.fov".
    const bool sameGroup = name.size() > d.group.size() && name.substr(0, d.group.size() + 1) == d.group + ".";
    const size_t typedLen = sameGroup ? name.size() - d.group.size() - 1 : name.size();
    const size_t candLen = sameGroup ? d.field.size() : d.name.size();
    const size_t whole = closeEnoughDistance(name, d.name, typedLen, candLen);
    if (closeEnough(whole, typedLen, candLen) && whole < bestD) bestD = whole, best = d.name;
    // also match on the field alone, for keys typed without their group (ranked one edit worse)
    const size_t field = closeEnoughDistance(last, d.field, last.size(), d.field.size());
    if (closeEnough(field, last.size(), d.field.size()) && field + 1 < bestD) bestD = field + 1, best = d.name;
  }
  return best;
}

std::string suggestName(std::string_view name, const std::vector<std::string>& candidates) {
  std::string best;
  size_t bestD = SIZE_MAX;
  for (const auto& c : candidates) {
    const size_t d = closeEnoughDistance(name, c, name.size(), c.size());
    if (closeEnough(d, name.size(), c.size()) && d < bestD) bestD = d, best = c;
  }
  return best;
}

std::vector<std::string> paramGroups() {
  std::vector<std::string> g;
  for (const auto& d : paramTable())
    if (std::find(g.begin(), g.end(), d.group) == g.end()) g.push_back(d.group);
  return g;
}

const std::map<std::string, float>& defaultBlendshapes() {
  static const std::map<std::string, float> w = {
      {"jawOpen", 0.12f},          {"mouthLowerDown_L", 0.45f}, {"mouthLowerDown_R", 0.45f},
      {"mouthSmile_L", 0.7f},      {"mouthSmile_R", 0.7f},      {"mouthUpperUp_L", 0.5f},
      {"mouthUpperUp_R", 0.5f},
  };
  return w;
}

Look::Look() : blendshapes(defaultBlendshapes()) {
  values_.reserve(paramTable().size());
  for (const auto& d : paramTable()) values_.push_back(d.def);
}

void Look::reset(P id) { values_[int(id)] = paramDesc(id).def; }

void Look::resetGroup(const std::string& group) {
  const auto& t = paramTable();
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i].group == group) values_[i] = t[i].def;
}

std::string resolveLookPath(const Look& look, const std::string& path) {
  if (path.empty() || path[0] == '/' || look.baseDir.empty()) return path;
  return look.baseDir + "/" + path;
}

bool Look::isDefault(P id) const { return values_[int(id)] == paramDesc(id).def; }

std::string validateParamValue(P id, const ParamValue& v) {
  const ParamDesc& d = paramDesc(id);
  auto range = [&](float x) -> std::string {
    if (!std::isfinite(x)) return "is not a finite number";
    if (x < d.min || x > d.max)
      return "value " + fmtFloat(x) + " is out of range [" + fmtFloat(d.min) + ", " + fmtFloat(d.max) + "]";
    return "";
  };
  switch (d.type) {
    case ParamType::Float: return range(v.v.x);
    case ParamType::Int:
    case ParamType::Bool:
    case ParamType::Enum: return range(float(v.i));
    case ParamType::Color:
    case ParamType::Vec3:
      for (int k = 0; k < 3; ++k)
        if (auto e = range(v.v[k]); !e.empty()) return "component " + std::to_string(k) + ": " + e;
      return "";
    case ParamType::Curve:
      if (v.curve.size() < 2) return "a curve needs at least 2 control points";
      if (v.curve.size() > 64) return "a curve has at most 64 control points";
      for (size_t k = 0; k < v.curve.size(); ++k) {
        const auto& p = v.curve[k];
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) return "control point " + std::to_string(k) + " is not finite";
        if (p.x < 0 || p.x > 1 || p.y < 0 || p.y > 1) return "control point " + std::to_string(k) + " is outside [0,1]";
        if (k > 0 && p.x <= v.curve[k - 1].x) return "control point x values must increase";
      }
      return "";
    case ParamType::Path:
      if (v.path.size() > 4096) return "path is longer than 4096 characters";
      if (id == P::env_path) return environmentPathError(v.path);  // what the loader accepts
      return "";
  }
  return "";
}

// Whether x (as typed: `typed`, shown in the message) may be a value of the Float/Int/Vec3/Colour
// parameter id: in [min, max] and, when `integer`, whole; checked before any conversion.
static std::string checkParamNumber(P id, double x, const std::string& typed, bool integer) {
  const ParamDesc& d = paramDesc(id);
  if (integer && x != std::floor(x)) return "expected an integer, got " + typed;
  // Compared as doubles, before any conversion: the user's own text is in the message.
  if (!(x >= double(d.min) && x <= double(d.max)))
    return "value " + typed + " is out of range [" + fmtFloat(d.min) + ", " + fmtFloat(d.max) + "]";
  return "";
}

std::string parseParamValue(P id, std::string_view text, ParamValue& out) {
  const ParamDesc& d = paramDesc(id);
  ParamValue v = d.def;
  const std::string s = trim(text);
  // A number component: decimal only, range-checked as typed, then converted.
  auto number = [&](const std::string& t, float& into, bool integer) -> std::string {
    double x = 0.0;
    if (!parseDecimal(t, x)) return std::string(integer ? "expected an integer" : "expected a number") + ", got '" + t + "'";
    if (auto e = checkParamNumber(id, x, t, integer); !e.empty()) return e;
    into = float(x);
    return "";
  };
  switch (d.type) {
    case ParamType::Float:
      if (auto e = number(s, v.v.x, false); !e.empty()) return e;
      break;
    case ParamType::Int: {
      float x = 0.0f;
      if (auto e = number(s, x, true); !e.empty()) return e;
      v.i = int(x);  // within [min, max], which are ints
      break;
    }
    case ParamType::Bool:
      if (s == "true" || s == "1" || s == "on") v.i = 1;
      else if (s == "false" || s == "0" || s == "off") v.i = 0;
      else return "expected true or false, got '" + s + "'";
      break;
    case ParamType::Enum: {
      auto it = std::find(d.options.begin(), d.options.end(), s);
      if (it == d.options.end()) {
        std::string all;
        for (auto& o : d.options) all += (all.empty() ? "" : ", ") + o;
        return "'" + s + "' is not one of: " + all;
      }
      v.i = int(it - d.options.begin());
      break;
    }
    case ParamType::Color:
    case ParamType::Vec3: {
      std::string t = s;
      std::replace(t.begin(), t.end(), ',', ' ');
      std::istringstream in(t);
      std::string a[3], extra;
      if (!(in >> a[0] >> a[1] >> a[2]) || (in >> extra)) return "expected three numbers 'x,y,z', got '" + s + "'";
      for (int k = 0; k < 3; ++k) {
        double x = 0.0;
        if (!parseDecimal(a[k], x)) return "expected three numbers 'x,y,z', got '" + s + "'";
        if (auto e = checkParamNumber(id, x, a[k], false); !e.empty()) return "component " + std::to_string(k) + ": " + e;
        v.v[k] = float(x);
      }
      break;
    }
    case ParamType::Curve: {
      v.curve.clear();
      std::istringstream in(s);
      std::string pt;
      while (std::getline(in, pt, ';')) {
        std::string q = pt;
        std::replace(q.begin(), q.end(), ',', ' ');
        std::istringstream p(q);
        std::string xs, ys, extra;
        double cx = 0.0, cy = 0.0;
        if (!(p >> xs >> ys) || (p >> extra) || !parseDecimal(xs, cx) || !parseDecimal(ys, cy))
          return "expected control points 'x y; x y; ...', got '" + s + "'";
        if (!(cx >= 0.0 && cx <= 1.0 && cy >= 0.0 && cy <= 1.0))
          return "control point " + std::to_string(v.curve.size()) + " (" + xs + " " + ys + ") is outside [0,1]";
        v.curve.push_back(glm::vec2(float(cx), float(cy)));
      }
      break;
    }
    case ParamType::Path: v.path = s; break;
  }
  if (auto e = validateParamValue(id, v); !e.empty()) return e;
  out = v;
  return "";
}

std::string formatParamValue(P id, const ParamValue& v) {
  const ParamDesc& d = paramDesc(id);
  switch (d.type) {
    case ParamType::Float: return fmtFloat(v.v.x);
    case ParamType::Int: return std::to_string(v.i);
    case ParamType::Bool: return v.i ? "true" : "false";
    case ParamType::Enum: return v.i >= 0 && size_t(v.i) < d.options.size() ? d.options[v.i] : "?";
    case ParamType::Color:
    case ParamType::Vec3: return fmtFloat(v.v.x) + "," + fmtFloat(v.v.y) + "," + fmtFloat(v.v.z);
    case ParamType::Curve: {
      std::string s;
      for (auto& p : v.curve) s += (s.empty() ? "" : "; ") + fmtFloat(p.x) + " " + fmtFloat(p.y);
      return s;
    }
    case ParamType::Path: return v.path;
  }
  return "";
}

namespace {

// Fritsch-Carlson monotone cubic Hermite tangents of a curve with >= 2 points.
std::vector<float> monotoneTangents(const Curve& c) {
  const size_t n = c.size();
  std::vector<float> delta(n - 1), m(n);
  for (size_t k = 0; k + 1 < n; ++k) delta[k] = (c[k + 1].y - c[k].y) / (c[k + 1].x - c[k].x);
  m[0] = delta[0];
  m[n - 1] = delta[n - 2];
  for (size_t k = 1; k + 1 < n; ++k)
    m[k] = (delta[k - 1] * delta[k] <= 0) ? 0.0f : (delta[k - 1] + delta[k]) * 0.5f;
  for (size_t k = 0; k + 1 < n; ++k) {
    if (delta[k] == 0) { m[k] = m[k + 1] = 0; continue; }
    float a = m[k] / delta[k], b = m[k + 1] / delta[k];
    float s = a * a + b * b;
    if (s > 9) {
      float t = 3 / std::sqrt(s);
      m[k] = t * a * delta[k];
      m[k + 1] = t * b * delta[k];
    }
  }
  return m;
}

float evalWithTangents(const Curve& c, const std::vector<float>& m, float x) {
  if (x <= c.front().x) return c.front().y;
  if (x >= c.back().x) return c.back().y;
  const size_t n = c.size();
  size_t k = 0;
  while (k + 2 < n && x > c[k + 1].x) ++k;
  const float h = c[k + 1].x - c[k].x, t = (x - c[k].x) / h;
  const float t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * c[k].y + (t3 - 2 * t2 + t) * h * m[k] + (-2 * t3 + 3 * t2) * c[k + 1].y +
         (t3 - t2) * h * m[k + 1];
}

}  // namespace

float evalCurve(const Curve& c, float x) {
  if (c.empty()) return 0.0f;
  if (c.size() == 1) return c.front().y;
  return evalWithTangents(c, monotoneTangents(c), x);
}

void sampleCurve(const Curve& c, int count, float* out) {
  if (c.size() < 2) {
    for (int i = 0; i < count; ++i) out[i] = c.empty() ? 0.0f : c.front().y;
    return;
  }
  const std::vector<float> m = monotoneTangents(c);  // once for all samples
  for (int i = 0; i < count; ++i) out[i] = evalWithTangents(c, m, count > 1 ? float(i) / float(count - 1) : 0.0f);
}

std::string lookGlslDeclarations() {
  std::ostringstream o;
  o << "// Generated from render/core/look_params.inc by lookGlslDeclarations().\n";
  for (const auto& g : paramGroups()) {
    std::ostringstream members;
    for (const auto& d : paramTable()) {
      if (d.group != g) continue;
      switch (d.type) {
        case ParamType::Float: members << "  float " << d.field << ";\n"; break;
        case ParamType::Int:
        case ParamType::Enum: members << "  int " << d.field << ";\n"; break;
        case ParamType::Bool: members << "  bool " << d.field << ";\n"; break;
        case ParamType::Color:
        case ParamType::Vec3: members << "  vec3 " << d.field << ";\n"; break;
        case ParamType::Curve: members << "  float " << d.field << "[ET_CURVE_SAMPLES];\n"; break;
        case ParamType::Path: break;
      }
      if (d.type == ParamType::Enum) {
        for (size_t k = 0; k < d.options.size(); ++k) {
          std::string def = d.group + "_" + d.field + "_" + d.options[k];
          std::transform(def.begin(), def.end(), def.begin(), ::toupper);
          o << "#define " << def << " " << k << "\n";
        }
      }
    }
    if (members.str().empty()) continue;
    o << "struct Look_" << g << " {\n" << members.str() << "};\nuniform Look_" << g << " " << g << ";\n";
  }
  return o.str();
}

}  // namespace eyetooth
