// The look's options, shared by every command that builds a look: --preset, --mesh, --view,
// --set (the Look group), with --gl and --verbose for the ones that render (shared_options.h).
#pragma once
#include <string>
#include <vector>

#include "app/cli_args.h"
#include "render/core/params.h"

namespace eyetooth {

cli::OptionSpec presetOption();  // -p, --preset FILE
cli::OptionSpec meshOption();    // --mesh FILE
cli::OptionSpec viewOption();    // --view NAME
cli::OptionSpec setOption();     // --set NAME=VALUE (repeatable)

// The four above, then --gl and --verbose: what a rendering command takes.
std::vector<cli::OptionSpec> lookOptionSpecs();
// Builds the look from --preset, --mesh and --set; returns "" or a one-line error.
std::string lookFromArgs(const cli::ParsedArgs& args, Look& look);
// The camera view to apply once the scene is known: --view NAME, or "face" when --mesh
// loaded a new head without a view (so it is framed); "" for none.
std::string viewFromArgs(const cli::ParsedArgs& args);

}  // namespace eyetooth
