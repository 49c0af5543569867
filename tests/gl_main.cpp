// main() of the GL test binary: creates the headless context once.
#include <gtest/gtest.h>

#include <cstdio>

#include "render/gl/gl_context.h"
#include "tests/gl_test.h"

namespace eyetooth::test {

namespace {
std::unique_ptr<GlContext> gContext;
std::unique_ptr<ShaderLibrary> gShaders;
}  // namespace

ShaderLibrary& GlTest::shaders() {
  if (!gShaders) gShaders = std::make_unique<ShaderLibrary>(ShaderSources(EYETOOTH_SOURCE_SHADER_DIR));
  return *gShaders;
}

class GlEnvironment : public ::testing::Environment {
public:
  void SetUp() override {
    HeadlessOptions o;
    o.debug = true;
    gContext = createHeadlessContext(o);
    if (!enableGlDebug()) std::fprintf(stderr, "warning: no KHR_debug; GL errors are checked with glGetError only\n");
    const GlInfo info = queryGlInfo();
    std::fprintf(stderr, "GL: %s | %s (%s)\n", info.renderer.c_str(), info.version.c_str(),
                 gContext->platform().c_str());
  }
  void TearDown() override {
    gShaders.reset();
    gContext.reset();
  }
};

}  // namespace eyetooth::test

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ::testing::AddGlobalTestEnvironment(new eyetooth::test::GlEnvironment);
  return RUN_ALL_TESTS();
}
