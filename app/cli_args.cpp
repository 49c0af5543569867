#include "app/cli_args.h"

#include <cstdlib>
#include <sstream>

namespace eyetooth::cli {

std::string parseArgs(const std::vector<OptionSpec>& specs, const std::vector<std::string>& args,
                      ParsedArgs& out, size_t maxPositionals) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.size() > 2 && a.rfind("--", 0) == 0) {
      std::string name = a.substr(2), value;
      bool inlineValue = false;
      if (auto eq = name.find('='); eq != std::string::npos) {
        value = name.substr(eq + 1);
        name = name.substr(0, eq);
        inlineValue = true;
      }
      const OptionSpec* spec = nullptr;
      for (auto& s : specs)
        if (s.name == name) spec = &s;
      if (!spec) return "unknown option '--" + name + "' (see --help)";
      if (spec->metavar.empty()) {
        if (inlineValue) return "option '--" + name + "' takes no value";
        out.values[name] = {"1"};
        continue;
      }
      if (!inlineValue) {
        if (i + 1 >= args.size()) return "option '--" + name + "' needs a value " + spec->metavar;
        value = args[++i];
      }
      if (!spec->repeatable && out.values.count(name)) return "option '--" + name + "' given twice";
      out.values[name].push_back(value);
    } else if (a.size() > 1 && a[0] == '-' && !(a.size() > 1 && (std::isdigit((unsigned char)a[1]) || a[1] == '.'))) {
      return "unknown option '" + a + "' (options start with --; see --help)";
    } else {
      if (out.positionals.size() >= maxPositionals) return "unexpected argument '" + a + "' (see --help)";
      out.positionals.push_back(a);
    }
  }
  return "";
}

std::string formatOptions(const std::vector<OptionSpec>& specs) {
  std::ostringstream o;
  for (auto& s : specs) {
    std::string left = "  --" + s.name + (s.metavar.empty() ? "" : " " + s.metavar);
    if (left.size() < 26) left.resize(26, ' ');
    else left += "  ";
    o << left << s.help << (s.repeatable ? " (repeatable)" : "") << "\n";
  }
  return o.str();
}

std::string parseSize(const std::string& s, int maxDim, int& w, int& h) {
  const auto x = s.find('x');
  auto parseDim = [&](const std::string& t, int& out) {
    if (t.empty() || t.size() > 9) return false;
    for (char c : t)
      if (!std::isdigit((unsigned char)c)) return false;
    out = std::atoi(t.c_str());
    return true;
  };
  if (x == std::string::npos || !parseDim(s.substr(0, x), w) || !parseDim(s.substr(x + 1), h))
    return "size '" + s + "': expected WIDTHxHEIGHT, e.g. 1280x720";
  if (w < 1 || h < 1 || w > maxDim || h > maxDim)
    return "size '" + s + "': width and height must be 1.." + std::to_string(maxDim);
  return "";
}

}  // namespace eyetooth::cli
