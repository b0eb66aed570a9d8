// A test fixture with a current OpenGL 3.3 core context on a hidden window
// (render::HiddenGlContext), for tests of the renderer's pieces; skips without a display
// (scripts/test.sh starts Xvfb). A derived SetUp calls HiddenGlTest::SetUp() first and returns
// when IsSkipped().
#pragma once

#include <gtest/gtest.h>

#include <memory>

#include "app/render/hidden_gl_context.h"

namespace marionette::testing {

class HiddenGlTest : public ::testing::Test {
 protected:
  void SetUp() override {
    Result<std::unique_ptr<render::HiddenGlContext>> context = render::HiddenGlContext::Create();
    if (!context.ok()) GTEST_SKIP() << context.error().message;
    context_ = std::move(context).value();
  }

 private:
  std::unique_ptr<render::HiddenGlContext> context_;
};

}  // namespace marionette::testing
