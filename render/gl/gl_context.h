// A current OpenGL 4.5 core context, headless or windowed. The renderer only
// needs "a context is current"; it never knows which kind it runs in.
#pragma once
#include <memory>
#include <string>

namespace eyetooth {

class GlContext {
public:
  virtual ~GlContext() = default;
  virtual void makeCurrent() = 0;
  // How the context was made, e.g. "egl-surfaceless" or "glfw-window".
  virtual std::string platform() const = 0;
};

// Which EGL platform a headless context uses. Auto prefers a hardware EGL
// device (EGL_EXT_platform_device, e.g. NVIDIA servers) and falls back to
// Mesa's surfaceless platform (llvmpipe).
enum class HeadlessPlatform { Auto, Device, Surfaceless };

// Parses "auto" | "device" | "surfaceless"; false on anything else.
bool parseHeadlessPlatform(const std::string& s, HeadlessPlatform& out);

struct HeadlessOptions {
  HeadlessPlatform platform = HeadlessPlatform::Auto;  // env EYETOOTH_GL overrides Auto
  bool debug = false;                                  // create a KHR_debug context
};

// Creates and makes current a 4.5 core context without any window.
// Throws std::runtime_error naming every platform that was tried.
std::unique_ptr<GlContext> createHeadlessContext(const HeadlessOptions& options);

// GL_VENDOR / GL_RENDERER / GL_VERSION of the current context.
struct GlInfo {
  std::string vendor, renderer, version;
};
GlInfo queryGlInfo();

}  // namespace eyetooth
