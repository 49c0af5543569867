// The one place render/ gets OpenGL from. libepoxy resolves entry points for
// whichever context is current (EGL in the CLI and tests, GLX under GLFW).
#pragma once
#include <epoxy/gl.h>
