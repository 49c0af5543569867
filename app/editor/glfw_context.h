// The editor's window: a GLFW window with a current OpenGL 4.5 core context.
// Implements render/'s GlContext so the renderer runs in it unchanged.
#pragma once
#include <memory>
#include <string>

#include "render/gl/gl_context.h"

struct GLFWwindow;

namespace eyetooth::editor {

struct WindowGeometry {
  int x = -1, y = -1;        // screen position; -1: let the window manager place it
  int width = 1600, height = 900;
  bool maximized = false;
};

class GlfwContext : public GlContext {
public:
  // Initialises GLFW and opens the window. Throws std::runtime_error (e.g. no
  // DISPLAY, no GL 4.5) with the reason.
  GlfwContext(const std::string& title, const WindowGeometry& geometry);
  ~GlfwContext() override;
  GlfwContext(const GlfwContext&) = delete;
  GlfwContext& operator=(const GlfwContext&) = delete;

  void makeCurrent() override;
  std::string platform() const override { return "glfw-window"; }
  GLFWwindow* window() const { return window_; }
  WindowGeometry geometry() const;  // current, for the next run

private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace eyetooth::editor
