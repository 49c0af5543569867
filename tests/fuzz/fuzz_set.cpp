// libFuzzer target: `--set NAME=VALUE` (applyOverride, render/core/preset.h, which
// app/look_args.cpp applies to every --set). Each line of the input is one assignment,
// applied in order to one look, as a command line's --set flags are. Besides the sanitizers'
// findings: every value --set accepts is written back the way it is read (formatParamValue ->
// parseParamValue), and the look it builds saves as a preset that loads as the same look
// (part and blendshape names that are not UTF-8 come back with U+FFFD, as serializePreset
// documents; paths come back byte for byte). Run by scripts/fuzz.sh.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "render/core/json_path.h"
#include "render/core/preset.h"

namespace {

[[noreturn]] void fail(const std::string& what, const std::string& input) {
  std::fprintf(stderr, "fuzz_set: %s\n--- input ---\n%s\n---\n", what.c_str(), input.c_str());
  std::abort();
}

// The look as a saved preset holds it: names that are not UTF-8 written with U+FFFD.
eyetooth::Look asSaved(const eyetooth::Look& look) {
  eyetooth::Look out = look;
  out.parts.clear();
  out.blendshapes.clear();
  for (const auto& [name, o] : look.parts) out.parts[eyetooth::utf8Lossy(name)] = o;
  for (const auto& [name, w] : look.blendshapes) out.blendshapes[eyetooth::utf8Lossy(name)] = w;
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace eyetooth;
  const std::string input(reinterpret_cast<const char*>(data), size);
  Look look;
  std::vector<std::string> accepted;
  for (size_t start = 0; start <= input.size();) {
    size_t end = input.find('\n', start);
    if (end == std::string::npos) end = input.size();
    const std::string assignment = input.substr(start, end - start);
    start = end + 1;
    const Look before = look;
    if (!applyOverride(assignment, look).empty()) {
      if (look != before) fail("a refused --set '" + assignment + "' changed the look", input);
      continue;
    }
    accepted.push_back(assignment);
    for (int i = 0; i < kParamCount; ++i) {
      const P id = P(i);
      if (look[id] == before[id]) continue;
      const std::string text = formatParamValue(id, look[id]);
      ParamValue back;
      if (auto e = parseParamValue(id, text, back); !e.empty())
        fail(paramDesc(id).name + ": formatted value '" + text + "' does not parse: " + e, input);
      if (back != look[id]) fail(paramDesc(id).name + ": '" + text + "' parses to another value", input);
    }
  }
  if (accepted.empty()) return 0;
  absolutizeOverridePaths(accepted, look);  // as app/look_args.cpp does after the last --set
  const std::string saved = serializePreset(look);
  Look loaded;
  if (auto problems = parsePreset(saved, loaded); !problems.empty())
    fail("the look does not load back: " + problems[0].path + ": " + problems[0].message, saved);
  if (loaded != asSaved(look)) fail("save -> load changed the look", saved);
  return 0;
}
