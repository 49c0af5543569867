#include "app/cli_args.h"

#include <CLI/CLI.hpp>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <memory>

#include "render/core/params.h"

namespace eyetooth::cli {

namespace {

constexpr std::pair<const char*, char> kShortNames[] = {
    {"help", 'h'}, {"out", 'o'}, {"size", 's'}, {"preset", 'p'}, {"quiet", 'q'}, {"verbose", 'v'}, {"threads", 'j'},
};

constexpr size_t kHelpWidth = 100;  // columns of --help
constexpr size_t kNameColumn = 30;  // where the help text of an option starts

const OptionSpec kHelp = {"help", "", "Show this help and exit", false, "Help"};

// The table as parsed and listed: every subcommand's gets -h/--help.
std::vector<OptionSpec> withHelp(const std::vector<OptionSpec>& specs) {
  std::vector<OptionSpec> all = specs;
  bool has = false;
  for (const OptionSpec& s : specs) has |= s.name == kHelp.name;
  if (!has) all.push_back(kHelp);
  return all;
}

const OptionSpec* findLong(const std::vector<OptionSpec>& specs, const std::string& name) {
  for (const OptionSpec& s : specs)
    if (s.name == name) return &s;
  return nullptr;
}

const OptionSpec* findShort(const std::vector<OptionSpec>& specs, char c) {
  for (const OptionSpec& s : specs)
    if (shortName(s.name) == c) return &s;
  return nullptr;
}

// "-5", "-.5": a negative number, so a positional or a value, never an option.
bool looksNumeric(const std::string& a) {
  return a.size() > 1 && a[0] == '-' && (std::isdigit((unsigned char)a[1]) || a[1] == '.');
}

// An unknown "--name[=value]" or "-name": named without its value, with the nearest long name.
std::string unknownOption(const std::string& token, const std::vector<OptionSpec>& specs) {
  const std::string name = token.substr(0, token.find('='));
  const size_t start = name.find_first_not_of('-');
  std::vector<std::string> names;
  for (const OptionSpec& s : specs) names.push_back(s.name);
  const std::string hint = start == std::string::npos ? "" : suggestName(name.substr(start), names);
  return "unknown option '" + name + "' (" + (hint.empty() ? "see --help" : "did you mean '--" + hint + "'?") + ")";
}

// Checks the options and their values in the user's order before CLI11 sees them, so each
// mistake gets its one-line message in this project's words (CLI11 2.1 has no suggestions),
// and hands CLI11 the tokens in the forms it reads without guessing: "--name=" becomes
// "--name" "", "-o=x" becomes "-o" "x". What follows "--" is positional.
std::string checkTokens(const std::vector<OptionSpec>& specs, const std::vector<std::string>& args,
                        std::vector<std::string>& forCli, std::vector<std::string>& trailing) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--") {
      trailing.assign(args.begin() + long(i) + 1, args.end());
      return "";
    }
    std::string awaiting;  // the option whose value is the next argument
    const OptionSpec* spec = nullptr;
    if (a.size() > 2 && a.compare(0, 2, "--") == 0) {
      const size_t eq = a.find('=');
      const std::string name = a.substr(2, eq == std::string::npos ? std::string::npos : eq - 2);
      spec = findLong(specs, name);
      if (!spec) return unknownOption(a, specs);
      if (spec->metavar.empty() && eq != std::string::npos) return "option '--" + name + "' takes no value";
      if (!spec->metavar.empty() && eq == std::string::npos) awaiting = a;
      if (!spec->metavar.empty() && eq + 1 == a.size()) {
        forCli.insert(forCli.end(), {"--" + name, ""});
        continue;
      }
      forCli.push_back(a);
    } else if (a.size() > 1 && a[0] == '-' && !looksNumeric(a)) {
      // Short flags, bundled ("-qv"); the last may take a value ("-o x", "-ox", "-o=x").
      // "-size" is a long name with one dash, not -s with the value "ize".
      if (a.size() > 2 && findLong(specs, a.substr(1, a.find('=') - 1))) return unknownOption(a, specs);
      std::string token = a;
      for (size_t k = 1; k < a.size(); ++k) {
        if (a[k] == '=' && k > 1) return "option '" + a.substr(0, k) + "' takes no value";
        spec = findShort(specs, a[k]);
        if (!spec) return unknownOption(a, specs);
        if (spec->metavar.empty()) continue;
        if (k + 1 == a.size())
          awaiting = std::string("-") + a[k];
        else if (a[k + 1] == '=') {
          forCli.push_back(a.substr(0, k + 1));
          token = a.substr(k + 2);
        }
        break;
      }
      forCli.push_back(token);
    } else {
      forCli.push_back(a);  // a positional
    }
    if (!awaiting.empty()) {
      if (i + 1 >= args.size()) return "option '" + awaiting + "' needs a value " + spec->metavar;
      forCli.push_back(args[++i]);  // taken as it is, even "-30" or "--x"
    }
  }
  return "";
}

// `text` broken at spaces into lines of at most `width` (a longer word stays whole).
std::string wrap(const std::string& text, size_t width) {
  std::string out, line;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find(' ', start);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(start, end - start);
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      out += line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
    start = end + 1;
  }
  return out + line;
}

// GNU-style lines: "  -o, --out FILE" or "      --aovs LIST", help from column 30, wrapped.
class HelpFormatter : public CLI::Formatter {
 public:
  HelpFormatter() { column_width(kNameColumn); }
  std::string make_option(const CLI::Option* o, bool) const override {
    std::string left = "  " + make_option_name(o, false) + make_option_opts(o);
    if (left.size() + 2 > kNameColumn)
      left += "\n" + std::string(kNameColumn, ' ');  // at least two spaces
    else
      left.resize(kNameColumn, ' ');
    std::string desc = make_option_desc(o);
    for (size_t at = desc.find('\n'); at != std::string::npos; at = desc.find('\n', at + 1))
      desc.insert(at + 1, kNameColumn, ' ');
    return left + desc + "\n";
  }
  std::string make_group(std::string group, bool, std::vector<const CLI::Option*> opts) const override {
    std::string s = group + ":\n";
    for (const CLI::Option* o : opts) s += make_option(o, false);
    return s;
  }
  std::string make_option_name(const CLI::Option* o, bool) const override {
    const std::vector<std::string>& shorts = o->get_snames();
    return (shorts.empty() ? std::string("    ") : "-" + shorts[0] + ", ") + "--" + o->get_lnames()[0];
  }
  std::string make_option_opts(const CLI::Option* o) const override {
    const std::string metavar = o->get_type_name();  // empty for a flag
    return metavar.empty() ? "" : " " + metavar;
  }
  std::string make_option_desc(const CLI::Option* o) const override {
    return wrap(o->get_description(), kHelpWidth - kNameColumn);
  }
};

// The table as a CLI11 app: one option a spec, in order, its values kept as typed.
std::unique_ptr<CLI::App> makeApp(const std::vector<OptionSpec>& specs, std::vector<CLI::Option*>& options) {
  auto app = std::make_unique<CLI::App>();
  app->set_help_flag();  // --help is a table entry like the others
  app->allow_extras();   // what is left over is the positionals (unknown options never get here)
  app->formatter(std::make_shared<HelpFormatter>());
  for (const OptionSpec& s : specs) {
    std::string names = "--" + s.name;
    if (const char c = shortName(s.name)) names = std::string{'-', c, ','} + names;
    const std::string help = s.help + (s.repeatable ? " (repeatable)" : "");
    CLI::Option* o = s.metavar.empty() ? app->add_flag(names, help)->disable_flag_override()
                                       : app->add_option(names, help)->type_name(s.metavar);
    o->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)->group(s.group.empty() ? "Options" : s.group);
    options.push_back(o);
  }
  return app;
}

}  // namespace

char shortName(const std::string& longName) {
  for (const auto& [name, c] : kShortNames)
    if (longName == name) return c;
  return 0;
}

std::vector<OptionSpec> group(const std::string& title, std::vector<OptionSpec> specs) {
  for (OptionSpec& s : specs) s.group = title;
  return specs;
}

std::vector<OptionSpec> join(std::initializer_list<std::vector<OptionSpec>> tables) {
  std::vector<OptionSpec> all;
  for (const auto& t : tables) all.insert(all.end(), t.begin(), t.end());
  return all;
}

std::string parseArgs(const std::vector<OptionSpec>& specs, const std::vector<std::string>& args, ParsedArgs& out,
                      size_t maxPositionals) {
  const std::vector<OptionSpec> all = withHelp(specs);
  std::vector<std::string> tokens, trailing;
  if (auto e = checkTokens(all, args, tokens, trailing); !e.empty()) return e;
  std::vector<CLI::Option*> options;
  std::unique_ptr<CLI::App> app;
  try {
    app = makeApp(all, options);
    std::vector<std::string> reversed(tokens.rbegin(), tokens.rend());  // CLI11 reads from the back
    app->parse(reversed);
  } catch (const CLI::Error& e) {
    return e.what();
  }
  for (size_t k = 0; k < all.size(); ++k) {
    const OptionSpec& s = all[k];
    const std::vector<std::string>& r = options[k]->results();
    if (r.empty()) continue;
    if (s.metavar.empty()) {
      out.values[s.name] = {"1"};
      continue;
    }
    if (!s.repeatable && r.size() > 1)
      return "option '--" + s.name + "' given twice ('" + r[0] + "', then '" + r[1] + "'); it takes one value";
    out.values[s.name] = r;
  }
  std::vector<std::string> positionals = app->remaining();
  positionals.insert(positionals.end(), trailing.begin(), trailing.end());
  if (positionals.size() > maxPositionals)
    return "unexpected argument '" + positionals[maxPositionals] + "' (see --help)";
  out.positionals = positionals;
  return "";
}

std::string formatOptions(const std::vector<OptionSpec>& specs) {
  std::vector<CLI::Option*> options;
  const std::unique_ptr<CLI::App> app = makeApp(withHelp(specs), options);
  return HelpFormatter().make_groups(app.get(), CLI::AppFormatMode::Normal);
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

namespace {

// [+-]digits: what a whole number may look like.
bool isIntegerText(const std::string& t) {
  const size_t start = !t.empty() && (t[0] == '+' || t[0] == '-') ? 1 : 0;
  if (start == t.size()) return false;
  for (size_t i = start; i < t.size(); ++i)
    if (!std::isdigit((unsigned char)t[i])) return false;
  return true;
}

// [+-]digits[.digits][e[+-]digits] (either side of the point may be empty, not both).
bool isDecimalText(const std::string& t) {
  size_t i = !t.empty() && (t[0] == '+' || t[0] == '-') ? 1 : 0, digits = 0;
  while (i < t.size() && std::isdigit((unsigned char)t[i])) ++i, ++digits;
  if (i < t.size() && t[i] == '.')
    for (++i; i < t.size() && std::isdigit((unsigned char)t[i]); ++i) ++digits;
  if (digits == 0) return false;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    const size_t exp = i;
    while (i < t.size() && std::isdigit((unsigned char)t[i])) ++i;
    if (i == exp) return false;
  }
  return i == t.size();
}

}  // namespace

std::string parseInteger(const std::string& option, const std::string& text, long long lo, long long hi,
                         long long& out) {
  const std::string err =
      "--" + option + " '" + text + "': expected a whole number " + std::to_string(lo) + ".." + std::to_string(hi);
  if (!isIntegerText(text)) return err;
  errno = 0;
  const long long v = std::strtoll(text.c_str(), nullptr, 10);
  if (errno == ERANGE || v < lo || v > hi) return err;
  out = v;
  return "";
}

std::string parseInteger(const std::string& option, const std::string& text, int lo, int hi, int& out) {
  long long v = 0;
  if (auto e = parseInteger(option, text, (long long)lo, (long long)hi, v); !e.empty()) return e;
  out = int(v);
  return "";
}

std::string parseReal(const std::string& option, const std::string& text, double lo, double hi, double& out,
                      bool loOpen) {
  const std::string err = "--" + option + " '" + text + "': expected a number in " + (loOpen ? "(" : "[") +
                          formatReal(lo) + ", " + formatReal(hi) + "]";
  if (!isDecimalText(text)) return err;
  const double v = std::strtod(text.c_str(), nullptr);  // ±HUGE_VAL on overflow: out of range below
  if (!std::isfinite(v) || v > hi || (loOpen ? v <= lo : v < lo)) return err;
  out = v;
  return "";
}

std::string formatReal(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace eyetooth::cli
