#include "render/gl/gl_debug.h"

#include <atomic>
#include <cstdio>

#include "render/gl/gl.h"

namespace eyetooth {
namespace {

std::atomic<int> gErrors{0};
std::function<void(const std::string&)> gSink;

void GLAPIENTRY onDebugMessage(GLenum source, GLenum type, GLuint id, GLenum severity,
                               GLsizei length, const GLchar* message, const void*) {
  const bool error = type == GL_DEBUG_TYPE_ERROR || severity == GL_DEBUG_SEVERITY_HIGH;
  if (!error) return;  // performance/notification chatter stays quiet
  ++gErrors;
  std::string msg = "GL error: " + std::string(message, length > 0 ? size_t(length) : 0);
  if (gSink) gSink(msg);
  else std::fprintf(stderr, "%s\n", msg.c_str());
}

}  // namespace

bool enableGlDebug(std::function<void(const std::string&)> sink) {
  gSink = std::move(sink);
  if (!epoxy_has_gl_extension("GL_KHR_debug") && epoxy_gl_version() < 43) return false;
  glEnable(GL_DEBUG_OUTPUT);
  glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  glDebugMessageCallback(onDebugMessage, nullptr);
  glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
  return true;
}

int glErrorCount() {
  while (glGetError() != GL_NO_ERROR) ++gErrors;
  return gErrors.load();
}

void resetGlErrorCount() {
  while (glGetError() != GL_NO_ERROR) {}
  gErrors = 0;
}

}  // namespace eyetooth
