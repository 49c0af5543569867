// The command line of every subcommand: one table of OptionSpec drives both the parse and
// --help. CLI11 (2.1) does the parse: "--name value", "--name=value", "-o value", "-ovalue",
// bundled short flags ("-qv"), positionals, "--" before positionals that start with '-'.
// Strict, so mistakes are reported instead of guessed: an unknown option is an error (with
// "did you mean"), an option that takes one value given twice is an error, no abbreviations.
// Values stay the strings the user typed, so messages quote them exactly (0.2, not 0.200000003).
// docs/CLI.md.
#pragma once
#include <initializer_list>
#include <map>
#include <string>
#include <vector>

namespace eyetooth::cli {

struct OptionSpec {
  std::string name;     // long name, without "--"
  std::string metavar;  // empty: a boolean flag
  std::string help;
  bool repeatable = false;
  std::string group = "";  // the --help section it is listed in (see group()); "" = "Options"
};

// The short flags, one table for every subcommand, so -o is --out wherever both exist:
// -h --help, -o --out, -s --size, -p --preset, -q --quiet, -v --verbose, -j --threads.
// 0 for a long name without one.
char shortName(const std::string& longName);

// `specs` listed under `title` in --help.
std::vector<OptionSpec> group(const std::string& title, std::vector<OptionSpec> specs);
// The tables one after another (a subcommand's own options, then shared ones).
std::vector<OptionSpec> join(std::initializer_list<std::vector<OptionSpec>> tables);

struct ParsedArgs {
  std::map<std::string, std::vector<std::string>> values;  // by long name; flags map to {"1"}
  std::vector<std::string> positionals;
  bool has(const std::string& n) const { return values.count(n) > 0; }
  std::string get(const std::string& n, const std::string& def = "") const {
    auto it = values.find(n);
    return it == values.end() ? def : it->second.back();
  }
  std::vector<std::string> all(const std::string& n) const {
    auto it = values.find(n);
    return it == values.end() ? std::vector<std::string>{} : it->second;
  }
};

// Parses `args` (without the program and subcommand names) against `specs` plus -h/--help,
// which every table gets. Returns "" on success, else a one-line error naming the argument.
std::string parseArgs(const std::vector<OptionSpec>& specs, const std::vector<std::string>& args, ParsedArgs& out,
                      size_t maxPositionals = 0);

// The options of `specs` (and -h/--help) for --help, by group in the order the groups first
// appear: "Group:" then "  -o, --out FILE   help" lines, wrapped; a blank line between groups.
std::string formatOptions(const std::vector<OptionSpec>& specs);

// Parses "WxH" (1..maxDim each); returns "" or an error.
std::string parseSize(const std::string& s, int maxDim, int& w, int& h);

// Checked numbers for option values: plain decimal text only (no hex, inf, nan, spaces),
// converted without overflow. "" or "--NAME 'TEXT': expected ..." with TEXT as typed.
// A whole number in lo..hi.
std::string parseInteger(const std::string& option, const std::string& text, long long lo, long long hi,
                         long long& out);
std::string parseInteger(const std::string& option, const std::string& text, int lo, int hi, int& out);
// A finite number in [lo, hi], or (lo, hi] with loOpen.
std::string parseReal(const std::string& option, const std::string& text, double lo, double hi, double& out,
                      bool loOpen = false);
// A bound as the shortest decimal that reads back as the same double (0.2, 1000, 1e+20).
std::string formatReal(double v);

}  // namespace eyetooth::cli
