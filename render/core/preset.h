// Presets: a look as JSON. Format (docs/PRESETS.md):
//   { "format": "eyetooth-preset", "version": 1,
//     "<group>": { "<field>": value, ... }, ... }
// Absent keys take their defaults ({} is all defaults). Floats: numbers;
// int: integers; bool: true/false; enum: option name; colour/vec3: [x, y, z];
// curve: [[x, y], ...]; path: string.
#pragma once
#include <string>
#include <vector>

#include "render/core/params.h"

namespace eyetooth {

constexpr const char* kPresetFormat = "eyetooth-preset";
constexpr int kPresetVersion = 1;

struct PresetProblem {
  std::string path;     // JSON path, e.g. "camera.fov" or "<root>"
  std::string message;  // why
  std::string str(const std::string& file) const;  // "file: path: message"
};

// Parses `text` onto a copy of the defaults. On success (no problems) `out`
// is replaced; on any problem `out` is left untouched and every problem is
// returned.
std::vector<PresetProblem> parsePreset(const std::string& text, Look& out);

// Serializes every parameter, in table order, 2-space indented with a
// trailing newline. parsePreset(serializePreset(l)) == l, and the text is
// byte-identical on a second round trip.
std::string serializePreset(const Look& look);

// File helpers. loadPresetFile throws std::runtime_error with one line per
// problem ("file: path: message"), leaving `out` untouched.
void loadPresetFile(const std::string& path, Look& out);
void savePresetFile(const std::string& path, const Look& look);  // atomic

// A key as messages print it: plain keys as they are, others (empty, with dots, spaces, NUL,
// newlines) JSON-quoted and escaped. presetChildPath joins a JSON path and a key.
std::string presetKeyText(const std::string& key);
std::string presetChildPath(const std::string& parent, const std::string& key);

// Applies "group.field=value" overrides (CLI --set); returns error or "".
std::string applyOverride(const std::string& assignment, Look& look);

// The look with baseDir = `dir` and every relative path (Path parameters, part textures)
// rewritten to name the same file from there: relative again when it can be, absolute
// otherwise. savePresetFile() rebases to the preset's folder, so a preset saved elsewhere
// ("Save as" into another folder) still finds its maps.
Look rebaseLookPaths(const Look& look, const std::string& dir);

// Every relative path the user typed in these `--set` overrides (a Path parameter or a part
// texture) made absolute against the working directory, as command lines mean them.
void absolutizeOverridePaths(const std::vector<std::string>& assignments, Look& look);

}  // namespace eyetooth
