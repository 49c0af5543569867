// libFuzzer target: a preset's text, as `--preset FILE` and the editor read it (parsePreset,
// render/core/preset.h). Besides the sanitizers' findings, a preset that parses must keep
// the promise of docs/PRESETS.md: serialize -> parse gives the same look, and serializing
// that look again gives the same bytes. Run by scripts/fuzz.sh.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "render/core/preset.h"

namespace {

[[noreturn]] void fail(const char* what, const std::string& text) {
  std::fprintf(stderr, "fuzz_preset: %s\n--- text ---\n%s\n---\n", what, text.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace eyetooth;
  const std::string text(reinterpret_cast<const char*>(data), size);
  Look look;
  if (!parsePreset(text, look).empty()) {
    if (look != Look()) fail("a refused preset changed the look", text);
    return 0;
  }
  const std::string saved = serializePreset(look);
  Look again;
  if (auto problems = parsePreset(saved, again); !problems.empty())
    fail(("the saved preset does not load: " + problems[0].path + ": " + problems[0].message).c_str(), saved);
  if (again != look) fail("save -> load changed the look", saved);
  if (serializePreset(again) != saved) fail("save -> load -> save is not byte-identical", saved);
  return 0;
}
