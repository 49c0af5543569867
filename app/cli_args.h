// A small, strict command-line parser: "--name value", "--name=value",
// boolean "--flag", repeatable options, positionals. No abbreviations, no
// bundling, so mistakes are reported instead of guessed.
#pragma once
#include <map>
#include <string>
#include <vector>

namespace eyetooth::cli {

struct OptionSpec {
  std::string name;         // without "--"
  std::string metavar;      // empty: a boolean flag
  std::string help;
  bool repeatable = false;
};

struct ParsedArgs {
  std::map<std::string, std::vector<std::string>> values;  // flags map to {"1"}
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

// Returns "" on success, else a one-line error naming the bad argument.
std::string parseArgs(const std::vector<OptionSpec>& specs, const std::vector<std::string>& args,
                      ParsedArgs& out, size_t maxPositionals = 0);

// "  --name METAVAR   help" lines for --help output.
std::string formatOptions(const std::vector<OptionSpec>& specs);

// Parses "WxH" (1..maxDim each); returns "" or an error.
std::string parseSize(const std::string& s, int maxDim, int& w, int& h);

}  // namespace eyetooth::cli
