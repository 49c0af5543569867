#include <gtest/gtest.h>

#include "app/cli_args.h"

using namespace eyetooth::cli;

static const std::vector<OptionSpec> kSpecs = {
    {"out", "FILE", "output"}, {"set", "K=V", "override", true}, {"quiet", "", "quiet"}};

TEST(CliArgs, ParsesValuesFlagsAndRepeats) {
  ParsedArgs a;
  ASSERT_EQ(parseArgs(kSpecs, {"--out", "x.png", "--set=a=1", "--set", "b=2", "--quiet"}, a), "");
  EXPECT_EQ(a.get("out"), "x.png");
  EXPECT_EQ(a.all("set"), (std::vector<std::string>{"a=1", "b=2"}));
  EXPECT_TRUE(a.has("quiet"));
}

TEST(CliArgs, RejectsMistakes) {
  ParsedArgs a;
  EXPECT_NE(parseArgs(kSpecs, {"--nope"}, a).find("unknown option '--nope'"), std::string::npos);
  EXPECT_NE(parseArgs(kSpecs, {"--out"}, a).find("needs a value"), std::string::npos);
  ParsedArgs b;
  EXPECT_NE(parseArgs(kSpecs, {"--out", "a", "--out", "b"}, b).find("twice"), std::string::npos);
  ParsedArgs c;
  EXPECT_NE(parseArgs(kSpecs, {"stray"}, c).find("unexpected argument"), std::string::npos);
  ParsedArgs d;
  EXPECT_NE(parseArgs(kSpecs, {"-o"}, d).find("unknown option"), std::string::npos);
  ParsedArgs e;
  EXPECT_NE(parseArgs(kSpecs, {"--quiet=1"}, e).find("takes no value"), std::string::npos);
}

TEST(CliArgs, ParsesSizes) {
  int w = 0, h = 0;
  EXPECT_EQ(parseSize("320x240", 16384, w, h), "");
  EXPECT_EQ(w, 320);
  EXPECT_EQ(h, 240);
  for (const char* bad : {"0x0", "-5x10", "100000x100000", "10", "x10", "10x", "axb", "10x10x10", "1e3x10"})
    EXPECT_NE(parseSize(bad, 16384, w, h), "") << bad;
}
