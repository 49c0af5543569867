#include <gtest/gtest.h>

#include <sstream>

#include "app/cli_args.h"

using namespace eyetooth::cli;

static const std::vector<OptionSpec> kSpecs = {
    {"out", "FILE", "output", false, "Output"}, {"size", "WxH", "size", false, "Output"},
    {"set", "K=V", "override", true, "Look"},   {"turn", "DEG", "turn", false, "Look"},
    {"quiet", "", "quiet", false, "Pipeline"},  {"verbose", "", "verbose", false, "Pipeline"}};

static std::string parse(const std::vector<std::string>& args, ParsedArgs& a, size_t positionals = 0) {
  return parseArgs(kSpecs, args, a, positionals);
}

TEST(CliArgs, ParsesValuesFlagsAndRepeats) {
  ParsedArgs a;
  ASSERT_EQ(parse({"--out", "x.png", "--set=a=1", "--set", "b=2", "--quiet"}, a), "");
  EXPECT_EQ(a.get("out"), "x.png");
  EXPECT_EQ(a.all("set"), (std::vector<std::string>{"a=1", "b=2"}));
  EXPECT_TRUE(a.has("quiet"));
  EXPECT_FALSE(a.has("verbose"));
}

TEST(CliArgs, RejectsMistakes) {
  ParsedArgs a;
  EXPECT_NE(parse({"--nope"}, a).find("unknown option '--nope'"), std::string::npos);
  EXPECT_NE(parse({"--nope=3"}, a).find("unknown option '--nope' ("), std::string::npos);
  EXPECT_NE(parse({"--out"}, a).find("option '--out' needs a value FILE"), std::string::npos);
  EXPECT_NE(parse({"-o"}, a).find("option '-o' needs a value FILE"), std::string::npos);
  EXPECT_NE(parse({"stray"}, a).find("unexpected argument 'stray'"), std::string::npos);
  EXPECT_NE(parse({"-x"}, a).find("unknown option '-x' (see --help)"), std::string::npos);
  EXPECT_NE(parse({"---out"}, a).find("unknown option '---out'"), std::string::npos);
  EXPECT_NE(parse({"--quiet=1"}, a).find("option '--quiet' takes no value"), std::string::npos);
  EXPECT_NE(parse({"-q=1"}, a).find("option '-q' takes no value"), std::string::npos);
}

TEST(CliArgs, OptionGivenTwiceIsAnError) {
  ParsedArgs a;
  EXPECT_EQ(parse({"--out", "a.png", "-o", "b.png"}, a),
            "option '--out' given twice ('a.png', then 'b.png'); it takes one value");
  ParsedArgs b;  // a flag twice says the same thing twice: harmless
  EXPECT_EQ(parse({"-q", "--quiet"}, b), "");
  EXPECT_TRUE(b.has("quiet"));
}

TEST(CliArgs, ShortFlags) {
  ParsedArgs a;
  ASSERT_EQ(parse({"-o", "x.png", "-s64x48", "-qv"}, a), "");
  EXPECT_EQ(a.get("out"), "x.png");
  EXPECT_EQ(a.get("size"), "64x48");
  EXPECT_TRUE(a.has("quiet") && a.has("verbose"));
  ParsedArgs b;  // "-o=x": the value after '=', as with long names; a bundle may end in one that takes a value
  ASSERT_EQ(parse({"-o=y.exr", "-qs", "8x8"}, b), "");
  EXPECT_EQ(b.get("out"), "y.exr");
  EXPECT_EQ(b.get("size"), "8x8");
  EXPECT_TRUE(b.has("quiet"));
  ParsedArgs h;  // every table gets -h/--help
  ASSERT_EQ(parse({"-h"}, h), "");
  EXPECT_TRUE(h.has("help"));
  EXPECT_EQ(shortName("out"), 'o');
  EXPECT_EQ(shortName("size"), 's');
  EXPECT_EQ(shortName("help"), 'h');
  EXPECT_EQ(shortName("set"), 0);
}

TEST(CliArgs, SuggestsTheNearestOption) {
  ParsedArgs a;
  EXPECT_EQ(parse({"--sise", "8x8"}, a), "unknown option '--sise' (did you mean '--size'?)");
  EXPECT_EQ(parse({"--ot=x.png"}, a), "unknown option '--ot' (did you mean '--out'?)");
  EXPECT_EQ(parse({"--quite"}, a), "unknown option '--quite' (did you mean '--quiet'?)");
  // One dash before a long name is that name mistyped, not -s with the value "ize".
  EXPECT_EQ(parse({"-size", "8x8"}, a), "unknown option '-size' (did you mean '--size'?)");
  EXPECT_EQ(parse({"-quiet"}, a), "unknown option '-quiet' (did you mean '--quiet'?)");
  EXPECT_EQ(parse({"--frobnicate"}, a), "unknown option '--frobnicate' (see --help)");
}

TEST(CliArgs, NegativeNumbersAreValuesAndPositionals) {
  ParsedArgs a;
  ASSERT_EQ(parse({"--set", "post.exposure=-1", "--turn", "-30", "-5", "-.5"}, a, 2), "");
  EXPECT_EQ(a.get("set"), "post.exposure=-1");
  EXPECT_EQ(a.get("turn"), "-30");
  EXPECT_EQ(a.positionals, (std::vector<std::string>{"-5", "-.5"}));
  ParsedArgs b;  // a value is taken as it is, even when it looks like an option
  ASSERT_EQ(parse({"--out", "--quiet", "-s", "-1x2"}, b), "");
  EXPECT_EQ(b.get("out"), "--quiet");
  EXPECT_EQ(b.get("size"), "-1x2");
  EXPECT_FALSE(b.has("quiet"));
}

TEST(CliArgs, PositionalsAndDoubleDash) {
  ParsedArgs a;
  ASSERT_EQ(parse({"a.exr", "--quiet", "b.exr"}, a, 2), "");
  EXPECT_EQ(a.positionals, (std::vector<std::string>{"a.exr", "b.exr"}));
  ParsedArgs b;
  ASSERT_EQ(parse({"-q", "--", "--odd-name.exr"}, b, 1), "");
  EXPECT_EQ(b.positionals, (std::vector<std::string>{"--odd-name.exr"}));
  ParsedArgs c;  // "--name=": an empty value, not the next argument
  ASSERT_EQ(parse({"--out=", "x.exr"}, c, 1), "");
  EXPECT_EQ(c.get("out", "unset"), "");
  EXPECT_EQ(c.positionals, (std::vector<std::string>{"x.exr"}));
}

TEST(CliArgs, HelpIsGroupedAndWrapped) {
  const std::string longHelp(30, 'w');
  std::vector<OptionSpec> specs = kSpecs;
  specs.push_back({"aovs", "LIST", longHelp + " " + longHelp + " " + longHelp + " end", false, "Output"});
  const std::string help = formatOptions(specs);
  // Groups in the order they first appear, then Help; short names where the table has them.
  const size_t output = help.find("Output:\n  -o, --out FILE"), look = help.find("\n\nLook:\n      --set K=V"),
               pipeline = help.find("\n\nPipeline:\n  -q, --quiet"), helpGroup = help.find("\n\nHelp:\n  -h, --help");
  EXPECT_EQ(output, 0u) << help;
  EXPECT_TRUE(output < look && look < pipeline && pipeline < helpGroup && helpGroup != std::string::npos) << help;
  EXPECT_NE(help.find("override (repeatable)"), std::string::npos) << help;
  // The options added later to a group are listed in it.
  EXPECT_LT(help.find("--aovs LIST"), look) << help;
  std::istringstream lines(help);
  for (std::string line; std::getline(lines, line);) EXPECT_LE(line.size(), 100u) << line;
  // Wrapped at 100 columns, the continuation under the help column.
  EXPECT_NE(help.find("\n" + std::string(30, ' ') + longHelp + " end\n"), std::string::npos) << help;
}

TEST(CliArgs, ParsesSizes) {
  int w = 0, h = 0;
  EXPECT_EQ(parseSize("320x240", 16384, w, h), "");
  EXPECT_EQ(w, 320);
  EXPECT_EQ(h, 240);
  for (const char* bad : {"0x0", "-5x10", "100000x100000", "10", "x10", "10x", "axb", "10x10x10", "1e3x10"})
    EXPECT_NE(parseSize(bad, 16384, w, h), "") << bad;
}

// #15 item 6: no unchecked casts; the value is quoted as typed.
TEST(CliArgs, ParsesWholeNumbersWithoutOverflow) {
  int n = 7;
  EXPECT_EQ(parseInteger("writers", "16", 1, 16, n), "");
  EXPECT_EQ(n, 16);
  EXPECT_EQ(parseInteger("writers", "+3", 1, 16, n), "");
  EXPECT_EQ(n, 3);
  for (const char* bad : {"1e20", "inf", "nan", "2147483648", "-2147483649", "99999999999999999999", "0", "17", "2.0",
                          " 5", "5 ", "0x10", "", "+", "-"}) {
    n = 7;
    EXPECT_EQ(parseInteger("writers", bad, 1, 16, n),
              "--writers '" + std::string(bad) + "': expected a whole number 1..16")
        << bad;
    EXPECT_EQ(n, 7) << bad;
  }
  long long seed = 0;
  EXPECT_EQ(parseInteger("seed", "4294967295", 0LL, 4294967295LL, seed), "");
  EXPECT_EQ(seed, 4294967295LL);
  EXPECT_NE(parseInteger("seed", "4294967296", 0LL, 4294967295LL, seed), "");
}

TEST(CliArgs, ParsesRealsAsTyped) {
  double v = 0;
  EXPECT_EQ(parseReal("fps", "0.2", 0, 1000, v, true), "");
  EXPECT_EQ(v, 0.2);
  EXPECT_EQ(parseReal("fps", "2.5e2", 0, 1000, v, true), "");
  EXPECT_EQ(v, 250.0);
  EXPECT_EQ(parseReal("angle", "-30", -36000, 36000, v), "");
  EXPECT_EQ(v, -30.0);
  EXPECT_EQ(parseReal("angle", ".5", -36000, 36000, v), "");
  EXPECT_EQ(v, 0.5);
  for (const char* bad :
       {"1e20", "1e400", "inf", "-inf", "nan", "0", "-1", "1000.1", "0x1p3", " 1", "1,5", "e5", "1e", "", "."}) {
    v = 7;
    EXPECT_EQ(parseReal("fps", bad, 0, 1000, v, true),
              "--fps '" + std::string(bad) + "': expected a number in (0, 1000]")
        << bad;
    EXPECT_EQ(v, 7) << bad;
  }
  // Bounds print as the shortest decimal of the double: 0.2, not 0.200000003.
  EXPECT_EQ(parseReal("exposure", "0.3", -0.2, 0.2, v), "--exposure '0.3': expected a number in [-0.2, 0.2]");
  EXPECT_EQ(formatReal(1e20), "1e+20");
  EXPECT_EQ(formatReal(36000), "36000");
}
