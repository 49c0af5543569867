// GL test support: one headless EGL context per test process (created by the
// environment in gl_main.cpp), KHR_debug on; GlTest fails a test during which
// the GL reported an error.
#pragma once
#include <gtest/gtest.h>

#include <memory>

#include "render/gl/gl_debug.h"
#include "render/gl/renderer.h"
#include "render/gl/shader_program.h"

namespace eyetooth::test {

class GlTest : public ::testing::Test {
protected:
  void SetUp() override { resetGlErrorCount(); }
  void TearDown() override { EXPECT_EQ(glErrorCount(), 0) << "the GL reported errors during this test"; }
  // A shader library reading the source tree's shaders/ (same as development builds).
  static ShaderLibrary& shaders();
};

}  // namespace eyetooth::test
