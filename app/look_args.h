// The options every rendering command shares: --preset, --set, --gl, --verbose.
#pragma once
#include <string>
#include <vector>

#include "app/cli_args.h"
#include "render/core/params.h"

namespace eyetooth {

std::vector<cli::OptionSpec> lookOptionSpecs();
// Builds the look from --preset, --mesh and --set; returns "" or a one-line error.
std::string lookFromArgs(const cli::ParsedArgs& args, Look& look);
// The camera view to apply once the scene is known: --view NAME, or "face" when --mesh
// loaded a new head without a view (so it is framed); "" for none.
std::string viewFromArgs(const cli::ParsedArgs& args);

}  // namespace eyetooth
