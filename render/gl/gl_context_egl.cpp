#include "render/gl/gl_context.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace eyetooth {

bool parseHeadlessPlatform(const std::string& s, HeadlessPlatform& out) {
  if (s == "auto") out = HeadlessPlatform::Auto;
  else if (s == "device") out = HeadlessPlatform::Device;
  else if (s == "surfaceless") out = HeadlessPlatform::Surfaceless;
  else return false;
  return true;
}

namespace {

class EglContext final : public GlContext {
public:
  EglContext(EGLDisplay d, EGLContext c, std::string platform)
      : display_(d), context_(c), platform_(std::move(platform)) {}
  ~EglContext() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    eglTerminate(display_);
  }
  void makeCurrent() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_);
  }
  std::string platform() const override { return platform_; }

private:
  EGLDisplay display_;
  EGLContext context_;
  std::string platform_;
};

bool hasExtension(const char* list, const char* name) {
  if (!list) return false;
  const size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)); p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

// Initializes `display` and creates a current 4.5 core context on it, or
// returns nullptr with `why` filled in.
std::unique_ptr<GlContext> tryDisplay(EGLDisplay display, const std::string& name, bool debug,
                                      std::string& why) {
  if (display == EGL_NO_DISPLAY) { why = name + ": no display"; return nullptr; }
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) { why = name + ": eglInitialize failed"; return nullptr; }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    eglTerminate(display);
    why = name + ": desktop OpenGL API unavailable";
    return nullptr;
  }
  const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                            EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                            EGL_CONTEXT_OPENGL_DEBUG, debug ? EGL_TRUE : EGL_FALSE, EGL_NONE};
  EGLContext ctx = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
  if (ctx == EGL_NO_CONTEXT) {
    eglTerminate(display);
    why = name + ": no OpenGL 4.5 core context (EGL error 0x" + std::to_string(eglGetError()) + ")";
    return nullptr;
  }
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
    eglDestroyContext(display, ctx);
    eglTerminate(display);
    why = name + ": eglMakeCurrent without a surface failed";
    return nullptr;
  }
  return std::make_unique<EglContext>(display, ctx, name);
}

std::unique_ptr<GlContext> tryDevices(bool debug, std::vector<std::string>& tried) {
  const char* clientExt = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!hasExtension(clientExt, "EGL_EXT_device_enumeration") ||
      !hasExtension(clientExt, "EGL_EXT_platform_device")) {
    tried.push_back("egl-device: EGL_EXT_platform_device not supported");
    return nullptr;
  }
  EGLDeviceEXT devices[16];
  EGLint count = 0;
  if (!eglQueryDevicesEXT(16, devices, &count) || count == 0) {
    tried.push_back("egl-device: no EGL devices");
    return nullptr;
  }
  for (EGLint i = 0; i < count; ++i) {
    const char* devExt = eglQueryDeviceStringEXT(devices[i], EGL_EXTENSIONS);
    const std::string name = "egl-device[" + std::to_string(i) + "]";
    if (hasExtension(devExt, "EGL_MESA_device_software")) {
      tried.push_back(name + ": software device, skipped");
      continue;
    }
    EGLDisplay d = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
    std::string why;
    if (auto ctx = tryDisplay(d, name, debug, why)) return ctx;
    tried.push_back(why);
  }
  return nullptr;
}

std::unique_ptr<GlContext> trySurfaceless(bool debug, std::vector<std::string>& tried) {
  const char* clientExt = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!hasExtension(clientExt, "EGL_MESA_platform_surfaceless")) {
    tried.push_back("egl-surfaceless: EGL_MESA_platform_surfaceless not supported");
    return nullptr;
  }
  EGLDisplay d = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  std::string why;
  if (auto ctx = tryDisplay(d, "egl-surfaceless", debug, why)) return ctx;
  tried.push_back(why);
  return nullptr;
}

}  // namespace

std::unique_ptr<GlContext> createHeadlessContext(const HeadlessOptions& options) {
  HeadlessPlatform platform = options.platform;
  if (platform == HeadlessPlatform::Auto) {
    if (const char* env = std::getenv("EYETOOTH_GL")) {
      if (!parseHeadlessPlatform(env, platform))
        throw std::runtime_error(std::string("EYETOOTH_GL='") + env +
                                 "' is not one of auto, device, surfaceless");
    }
  }
  std::vector<std::string> tried;
  std::unique_ptr<GlContext> ctx;
  if (platform == HeadlessPlatform::Auto || platform == HeadlessPlatform::Device)
    ctx = tryDevices(options.debug, tried);
  if (!ctx && (platform == HeadlessPlatform::Auto || platform == HeadlessPlatform::Surfaceless))
    ctx = trySurfaceless(options.debug, tried);
  if (!ctx) {
    std::string msg = "no headless OpenGL 4.5 core context; tried:";
    for (auto& t : tried) msg += " [" + t + "]";
    throw std::runtime_error(msg);
  }
  return ctx;
}

GlInfo queryGlInfo() {
  auto str = [](GLenum e) {
    const GLubyte* s = glGetString(e);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  return {str(GL_VENDOR), str(GL_RENDERER), str(GL_VERSION)};
}

}  // namespace eyetooth
