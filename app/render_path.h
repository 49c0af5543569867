// `eyetooth render --engine path`: the path-traced reference (render/offline/path_tracer.h),
// with the render command's look, size and output conventions (docs/REFERENCE_RENDER.md).
#pragma once
#include <string>

#include "app/cli_args.h"

namespace eyetooth {

class Look;

// The options only the path engine reads (appended to render's).
std::vector<cli::OptionSpec> pathRenderOptionSpecs();

// Renders `look` at w x h with the options in `args` and writes `out` (EXR: beauty plus the
// normal, depth and material layers; PNG/JPEG: tone-mapped). Returns an exit code.
int renderWithPathTracer(const cli::ParsedArgs& args, Look& look, int w, int h, const std::string& out,
                         bool transparent = false);

}  // namespace eyetooth
