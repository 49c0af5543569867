// The options every rendering command shares: --preset, --set, --gl, --verbose.
#pragma once
#include <string>
#include <vector>

#include "app/cli_args.h"
#include "render/core/params.h"

namespace eyetooth {

std::vector<cli::OptionSpec> lookOptionSpecs();
// Builds the look from --preset and --set; returns "" or a one-line error.
std::string lookFromArgs(const cli::ParsedArgs& args, Look& look);

}  // namespace eyetooth
