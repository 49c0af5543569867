// The look: every artist-facing parameter, described once in look_params.inc.
// ParamDesc is the table row; Look holds one value per row.
#pragma once
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace eyetooth {

enum class ParamType { Float, Int, Bool, Enum, Color, Vec3, Curve, Path };
const char* paramTypeName(ParamType t);

// Parameter ids: P::group_field, in table order.
enum class P : int {
#define ET_FLOAT(g, f, ...) g##_##f,
#define ET_INT(g, f, ...) g##_##f,
#define ET_BOOL(g, f, ...) g##_##f,
#define ET_ENUM(g, f, ...) g##_##f,
#define ET_COLOR(g, f, ...) g##_##f,
#define ET_VEC3(g, f, ...) g##_##f,
#define ET_CURVE(g, f, ...) g##_##f,
#define ET_PATH(g, f, ...) g##_##f,
#include "render/core/look_params.inc"
#undef ET_FLOAT
#undef ET_INT
#undef ET_BOOL
#undef ET_ENUM
#undef ET_COLOR
#undef ET_VEC3
#undef ET_CURVE
#undef ET_PATH
  Count
};
constexpr int kParamCount = int(P::Count);

using Curve = std::vector<glm::vec2>;  // control points, x strictly increasing, in [0,1]^2

// One value of any type. Only the member matching the parameter's type is used:
// Float -> v.x; Int/Bool/Enum -> i; Color/Vec3 -> v; Curve -> curve; Path -> path.
struct ParamValue {
  glm::vec3 v{0.0f};
  int i = 0;
  Curve curve;
  std::string path;
  bool operator==(const ParamValue& o) const {
    return v == o.v && i == o.i && curve == o.curve && path == o.path;
  }
  bool operator!=(const ParamValue& o) const { return !(*this == o); }
};

struct ParamDesc {
  std::string name;   // "group.field": JSON path, GLSL member, --set key
  std::string group;  // editor panel, JSON object, GLSL uniform struct
  std::string field;
  ParamType type;
  ParamValue def;
  float min = 0, max = 0;              // Float/Int/Vec3 (Color: min 0, max = HDR limit)
  std::string unit, help;
  std::vector<std::string> options;    // Enum option names
};

// The table, in declaration order; index with int(P::x).
const std::vector<ParamDesc>& paramTable();
const ParamDesc& paramDesc(P id);
// Lookup by "group.field"; nullopt when unknown.
std::optional<P> findParam(std::string_view name);
// Closest known name (edit distance) for "did you mean" messages; empty if none close.
std::string suggestParam(std::string_view name);
// Closest of `candidates` to `name`, or "" when none is close.
std::string suggestName(std::string_view name, const std::vector<std::string>& candidates);
// Groups in table order.
std::vector<std::string> paramGroups();

// The parameters of light i (light0..light3), for code that loops over the lights.
struct LightParams {
  P enabled, type, color, intensity, position;
  P shadow, softness;  // casts shadows; angular diameter of the source (deg)
};
extern const LightParams kLightParams[4];

// A preset's say about one part of a loaded scene ("parts": {"M_Face": {...}}): what the
// fixed table cannot name because it depends on the mesh.
struct PartOverride {
  std::string model;                            // shading model name (registry); "" = as mapped
  int visible = -1;                             // -1 unset, 0 hidden, 1 shown
  std::map<std::string, std::string> textures;  // texture slot -> file (relative: to the preset's folder)
  bool empty() const { return model.empty() && visible < 0 && textures.empty(); }
  bool operator==(const PartOverride& o) const {
    return model == o.model && visible == o.visible && textures == o.textures;
  }
  bool operator!=(const PartOverride& o) const { return !(*this == o); }
};

// Blendshape weights are in [kMinBlendshapeWeight, kMaxBlendshapeWeight] (0 = neutral, 1 = the full shape).
constexpr float kMinBlendshapeWeight = -1.0f, kMaxBlendshapeWeight = 2.0f;

// The default look's blendshape weights: the shipped ICT head's light smile with the teeth
// showing (ICT-FaceKit names; meshes without these shapes ignore them silently).
const std::map<std::string, float>& defaultBlendshapes();

class Look {
public:
  Look();  // every parameter at its default
  const ParamValue& operator[](P id) const { return values_[int(id)]; }
  ParamValue& operator[](P id) { return values_[int(id)]; }

  float f(P id) const { return values_[int(id)].v.x; }
  int i(P id) const { return values_[int(id)].i; }
  bool b(P id) const { return values_[int(id)].i != 0; }
  glm::vec3 v3(P id) const { return values_[int(id)].v; }
  const Curve& curve(P id) const { return values_[int(id)].curve; }
  const std::string& path(P id) const { return values_[int(id)].path; }

  void setF(P id, float x) { values_[int(id)].v.x = x; }
  void setI(P id, int x) { values_[int(id)].i = x; }
  void setV3(P id, glm::vec3 x) { values_[int(id)].v = x; }

  void reset(P id);
  void resetGroup(const std::string& group);
  bool isDefault(P id) const;

  // Blendshape weights by name ("blendshapes" in presets, --set blendshapes.NAME=w).
  std::map<std::string, float> blendshapes;
  // Part overrides by part name ("parts" in presets, --set parts.NAME.model=skin).
  std::map<std::string, PartOverride> parts;
  // Folder that relative paths (scene.mesh, env.path, textures) resolve against: the
  // preset's folder when loaded from a file, else "" (the working directory). Not saved,
  // not compared: the same look loaded from two places is the same look.
  std::string baseDir;
  // What the look is for, one or two sentences ("description" in presets; the docs and the
  // editor's preset list show it). Not a parameter: it does not change a pixel.
  std::string description;

  bool operator==(const Look& o) const {
    return values_ == o.values_ && blendshapes == o.blendshapes && parts == o.parts && description == o.description;
  }
  bool operator!=(const Look& o) const { return !(*this == o); }

private:
  std::vector<ParamValue> values_;
};

// A path of the look resolved against look.baseDir ("" stays "").
std::string resolveLookPath(const Look& look, const std::string& path);

// A decimal number as typed, surrounding blanks allowed: [+-]digits[.digits][e[+-]digits]. No
// hex, "inf" or "nan", no trailing text. ±HUGE_VAL when it overflows a double (callers
// range-check before converting to float or int). The one number syntax of --set and presets.
bool parseDecimal(std::string_view text, double& out);

// Parses a textual value ("1.5", "true", "filmic", "1,0.5,0.2", "0 1; 1 0.5")
// for `id`, range-checked; returns an error message (empty on success).
std::string parseParamValue(P id, std::string_view text, ParamValue& out);
// Formats a value the way parseParamValue reads it.
std::string formatParamValue(P id, const ParamValue& value);
// Checks type-independent constraints (range, finiteness, curve order).
std::string validateParamValue(P id, const ParamValue& value);

// Evaluates a curve at x in [0,1]: monotone cubic (Fritsch-Carlson) through the
// control points, clamped to the end values outside them.
float evalCurve(const Curve& c, float x);
// evalCurve at x = i/(count-1), i = 0..count-1, computing the tangents once.
void sampleCurve(const Curve& c, int count, float* out);

// GLSL declarations of the look uniforms: one struct per group and one
// uniform of it named after the group, plus #defines for enum options
// (e.g. POST_TONEMAP_FILMIC). Prepended to every shader.
std::string lookGlslDeclarations();

}  // namespace eyetooth
