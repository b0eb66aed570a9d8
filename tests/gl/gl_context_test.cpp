// Real OpenGL through the same stack the editor uses: GLFW window + context, glad loader.
// Needs a display (the test script starts Xvfb, where Mesa's llvmpipe provides OpenGL 3.3+);
// skips when there is none.
#include <GLFW/glfw3.h>  // GLFW_INCLUDE_NONE (set by marionette_gui_deps): no <GL/gl.h>
#include <glad/gl.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace {

constexpr int kSize = 64;  // framebuffer width and height, pixels

// A hidden window with a current OpenGL 3.3 core context and GL loaded, for each test.
class GlContextTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (glfwInit() == GLFW_FALSE) {
      GTEST_SKIP() << "glfwInit failed: no display (set DISPLAY, or run scripts/test.sh, which "
                      "starts Xvfb)";
    }
    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    window_ = glfwCreateWindow(kSize, kSize, "gl_context_test", nullptr, nullptr);
    ASSERT_NE(window_, nullptr) << "a display is there but it gives no OpenGL 3.3 core context";
    glfwMakeContextCurrent(window_);
    glad_version_ = gladLoadGL(glfwGetProcAddress);
    ASSERT_NE(glad_version_, 0) << "glad could not load OpenGL";
  }

  void TearDown() override {
    if (window_ != nullptr) glfwDestroyWindow(window_);
    glfwTerminate();
  }

  GLFWwindow* window_ = nullptr;
  int glad_version_ = 0;
};

TEST_F(GlContextTest, VersionIsAtLeast33Core) {
  GLint major = 0;
  GLint minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  EXPECT_GE(major * 10 + minor, 33) << "GL_VERSION " << glGetString(GL_VERSION);
  EXPECT_GE(GLAD_VERSION_MAJOR(glad_version_) * 10 + GLAD_VERSION_MINOR(glad_version_), 33);
  GLint profile = 0;
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  EXPECT_NE(profile & GL_CONTEXT_CORE_PROFILE_BIT, 0);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(GlContextTest, ClearedFramebufferReadsBackClearColour) {
  // An offscreen 64x64 RGBA8 framebuffer: unlike a hidden window's, its pixels are always owned.
  GLuint framebuffer = 0;
  GLuint colour = 0;
  glGenFramebuffers(1, &framebuffer);
  glGenRenderbuffers(1, &colour);
  glBindRenderbuffer(GL_RENDERBUFFER, colour);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, kSize, kSize);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
  ASSERT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), static_cast<GLenum>(GL_FRAMEBUFFER_COMPLETE));

  constexpr std::array<float, 4> kClear = {0.2F, 0.4F, 0.8F, 1.0F};  // RGBA, 0..1
  glViewport(0, 0, kSize, kSize);
  glClearColor(kClear[0], kClear[1], kClear[2], kClear[3]);
  glClear(GL_COLOR_BUFFER_BIT);
  std::vector<std::uint8_t> pixels(std::size_t{kSize} * kSize * 4);  // RGBA8, row by row
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, kSize, kSize, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));

  // 8-bit unorm conversion may round either way: one step of tolerance.
  int wrong = 0;
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    const float expected = kClear[i % 4] * 255.0F;
    if (std::abs(static_cast<float>(pixels[i]) - expected) > 1.0F) ++wrong;
  }
  EXPECT_EQ(wrong, 0) << "values that differ from the clear colour; first pixel: " << +pixels[0]
                      << " " << +pixels[1] << " " << +pixels[2] << " " << +pixels[3];

  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteRenderbuffers(1, &colour);
  glDeleteFramebuffers(1, &framebuffer);
}

}  // namespace
