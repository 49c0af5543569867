#include "app/editor/glfw_context.h"

#include <GLFW/glfw3.h>

#include <stdexcept>

namespace eyetooth::editor {

namespace {
std::string lastGlfwError() {
  const char* msg = nullptr;
  glfwGetError(&msg);
  return msg ? msg : "unknown GLFW error";
}
}  // namespace

GlfwContext::GlfwContext(const std::string& title, const WindowGeometry& g) {
  if (!glfwInit()) throw std::runtime_error("cannot open a window (" + lastGlfwError() + "); is DISPLAY set?");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);  // shown once placed, without a flash at the default spot
  glfwWindowHint(GLFW_MAXIMIZED, g.maximized ? GLFW_TRUE : GLFW_FALSE);
  window_ = glfwCreateWindow(g.width, g.height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    const std::string err = lastGlfwError();
    glfwTerminate();
    throw std::runtime_error("cannot create an OpenGL 4.5 core window: " + err);
  }
  if (g.x >= 0 && g.y >= 0 && !g.maximized) glfwSetWindowPos(window_, g.x, g.y);
  glfwShowWindow(window_);
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);
}

GlfwContext::~GlfwContext() {
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

void GlfwContext::makeCurrent() { glfwMakeContextCurrent(window_); }

WindowGeometry GlfwContext::geometry() const {
  WindowGeometry g;
  g.maximized = glfwGetWindowAttrib(window_, GLFW_MAXIMIZED) == GLFW_TRUE;
  glfwGetWindowPos(window_, &g.x, &g.y);
  glfwGetWindowSize(window_, &g.width, &g.height);
  return g;
}

}  // namespace eyetooth::editor
