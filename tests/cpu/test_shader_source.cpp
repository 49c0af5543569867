#include <gtest/gtest.h>

#include <map>

#include "render/gl/shader_source.h"

using namespace eyetooth;

TEST(ShaderSource, ResolvesIncludesOnceWithLineDirectives) {
  std::map<std::string, std::string> files = {
      {"a.glsl", "float a() { return 1.0; }\n"},
      {"b.glsl", "#include \"a.glsl\"\nfloat b() { return a(); }\n"},
  };
  auto read = [&](const std::string& f) -> std::optional<std::string> {
    auto it = files.find(f);
    if (it == files.end()) return std::nullopt;
    return it->second;
  };
  auto r = resolveIncludes("main.frag", "#include \"a.glsl\"\n#include \"b.glsl\"\nvoid main() {}\n", read);
  ASSERT_EQ(r.error, "");
  EXPECT_EQ(r.files, (std::vector<std::string>{"main.frag", "a.glsl", "b.glsl"}));
  // a.glsl only once
  EXPECT_EQ(r.text.find("float a()"), r.text.rfind("float a()"));
  // main.frag's own line 3 is announced once, after both includes; nothing follows it
  EXPECT_NE(r.text.find("#line 3 0\nvoid main() {}\n"), std::string::npos) << r.text;
  EXPECT_EQ(r.text.find("#line 2 0\n"), std::string::npos) << r.text;
}

TEST(ShaderSource, MissingIncludeNamesFileAndLine) {
  auto read = [](const std::string&) -> std::optional<std::string> { return std::nullopt; };
  auto r = resolveIncludes("x.frag", "void f();\n#include \"gone.glsl\"\n", read);
  EXPECT_EQ(r.error, "x.frag:2: cannot find #include \"gone.glsl\"");
}

TEST(ShaderSource, RecursionIsAnError) {
  auto read = [](const std::string& f) -> std::optional<std::string> { return "#include \"" + f + "x\"\n"; };
  auto r = resolveIncludes("x", "#include \"y\"\n", read);
  EXPECT_NE(r.error.find("deeper than 32"), std::string::npos);
}

TEST(ShaderSource, MapsMesaAndNvidiaLogs) {
  const std::vector<std::string> files = {"<prelude>", "surface.frag"};
  EXPECT_EQ(mapCompilerLog("1:12(5): error: `x' undeclared\n", files), "surface.frag:12: error: `x' undeclared\n");
  EXPECT_EQ(mapCompilerLog("1(7) : error C1008: undefined variable\n", files),
            "surface.frag:7: error C1008: undefined variable\n");
}

TEST(ShaderSource, EmbeddedCopiesMatchTheSourceTree) {
  ShaderSources disk(EYETOOTH_SOURCE_DIR "/shaders");
  ShaderSources embedded("");
  ASSERT_GT(kEmbeddedShaderCount, 3u);
  for (size_t i = 0; i < kEmbeddedShaderCount; ++i) {
    const std::string f(kEmbeddedShaders[i].path);
    EXPECT_EQ(embedded.read(f), disk.read(f)) << f;
  }
}
