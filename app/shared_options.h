// The options several subcommands share, declared once: each spec (name, metavar, help, the
// --help group it defaults to) and the check of its value, so that --gl or --supersample reads,
// is listed and fails the same way everywhere. The look's own options are in look_args.h.
#pragma once
#include <string>

#include "app/cli_args.h"
#include "render/gl/gl_context.h"

namespace eyetooth {

cli::OptionSpec glOption();           // --gl PLATFORM (Pipeline)
cli::OptionSpec verboseOption();      // -v, --verbose (Pipeline)
cli::OptionSpec quietOption();        // -q, --quiet (Pipeline)
cli::OptionSpec threadsOption();      // -j, --threads N (Pipeline)
cli::OptionSpec memoryLimitOption();  // --memory-limit SIZE (Pipeline)
cli::OptionSpec imageSizeOption();    // -s, --size WxH (Output)
cli::OptionSpec supersampleOption();  // --supersample S (Quality)

// --gl into `gl.platform`; "" or a one-line error.
std::string glFromArgs(const cli::ParsedArgs& args, HeadlessOptions& gl);
// --supersample: 1..4, `ss` unchanged without it; "" or a one-line error.
std::string supersampleFromArgs(const cli::ParsedArgs& args, int& ss);
// --threads: 1..256, `threads` unchanged without it; "" or a one-line error.
std::string threadsFromArgs(const cli::ParsedArgs& args, int& threads);

}  // namespace eyetooth
