// main() of the GL test binary: creates the headless context once.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

#if defined(__SANITIZE_ADDRESS__)
#define EYETOOTH_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define EYETOOTH_ASAN 1
#endif
#endif
#ifdef EYETOOTH_ASAN
#include <dlfcn.h>
#include <link.h>
#endif

#include "render/gl/gl_context.h"
#include "tests/gl_test.h"
#include "tests/test_files.h"

namespace eyetooth::test {

namespace {
std::unique_ptr<GlContext> gContext;
std::unique_ptr<ShaderLibrary> gShaders;
std::unique_ptr<testing::TempDir> gCacheDir;

// ASan builds (scripts/test-sanitize.sh): eglTerminate unloads Mesa's driver (swrast_dri.so),
// and LeakSanitizer, which checks at exit, then reports the driver's own allocations, whose
// pointers lived in its unmapped data, as leaks; their frames, in a module no longer mapped,
// are named after the test binary, so no suppression can single them out. RTLD_NODELETE keeps
// the driver mapped until exit, and the report keeps only real leaks.
void keepGlDriversLoaded() {
#ifdef EYETOOTH_ASAN
  dl_iterate_phdr(
      [](dl_phdr_info* info, size_t, void*) {
        if (info->dlpi_name && std::strstr(info->dlpi_name, "_dri.so"))
          dlopen(info->dlpi_name, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
        return 0;
      },
      nullptr);
#endif
}
}  // namespace

ShaderLibrary& GlTest::shaders() {
  if (!gShaders) gShaders = std::make_unique<ShaderLibrary>(ShaderSources(EYETOOTH_SOURCE_SHADER_DIR));
  return *gShaders;
}

class GlEnvironment : public ::testing::Environment {
public:
  void SetUp() override {
    // The disk caches (prefiltered environments, generated textures) of this process only: an
    // entry a developer's earlier build left in ~/.cache would hide a change to the code that
    // makes it (the key covers shader sources, not C++). Tests of the cache set their own.
    gCacheDir = std::make_unique<testing::TempDir>("gl-cache");
    setenv("EYETOOTH_CACHE_DIR", gCacheDir->dir.c_str(), 1);
    HeadlessOptions o;
    o.debug = true;
    gContext = createHeadlessContext(o);
    keepGlDriversLoaded();
    if (!enableGlDebug()) std::fprintf(stderr, "warning: no KHR_debug; GL errors are checked with glGetError only\n");
    const GlInfo info = queryGlInfo();
    std::fprintf(stderr, "GL: %s | %s (%s)\n", info.renderer.c_str(), info.version.c_str(),
                 gContext->platform().c_str());
  }
  void TearDown() override {
    gShaders.reset();
    gContext.reset();
    gCacheDir.reset();
  }
};

}  // namespace eyetooth::test

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ::testing::AddGlobalTestEnvironment(new eyetooth::test::GlEnvironment);
  return RUN_ALL_TESTS();
}
