// The grid's cached image (app/render/grid_image.h) against the same lines drawn directly, in a
// single-sampled framebuffer on real OpenGL (Mesa llvmpipe under Xvfb); skips without a display.
#include "app/render/grid_image.h"

#include <glad/gl.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "tests/support/hidden_gl_test.h"

namespace marionette::render {
namespace {

constexpr int kWidth = 96, kHeight = 64;  // the framebuffer, pixels

class GridImageTest : public testing::HiddenGlTest {
 protected:
  void SetUp() override {
    HiddenGlTest::SetUp();
    if (IsSkipped()) return;
    glGenFramebuffers(1, &framebuffer_);
    glGenRenderbuffers(1, &color_);
    glBindRenderbuffer(GL_RENDERBUFFER, color_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, kWidth, kHeight);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
    ASSERT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), GLenum{GL_FRAMEBUFFER_COMPLETE});
    Result<GlProgram> lines = BuildProgram("lines.vert", "lines.frag");
    ASSERT_TRUE(lines.ok()) << lines.error().message;
    lines_ = std::move(lines).value();
    grid_ = std::make_unique<ColoredGeometry>();
    for (int i = -4; i <= 4; ++i) {  // a 9 × 9 grid on y = 0, 0.25 apart
      const double u = 0.25 * i;
      grid_->AddLine(Vec3(u, 0, -1), Vec3(u, 0, 1), Color(0.9F, 0.4F, 0.2F, 1.0F));
      grid_->AddLine(Vec3(-1, 0, u), Vec3(1, 0, u), Color(0.3F, 0.8F, 0.5F, 1.0F));
    }
  }
  void TearDown() override {
    grid_.reset();
    lines_ = GlProgram();
    if (framebuffer_ != 0) glDeleteFramebuffers(1, &framebuffer_);
    if (color_ != 0) glDeleteRenderbuffers(1, &color_);
  }

  // Looking down the y axis, tilted so the lines are not axis-aligned on screen.
  static Eigen::Matrix4f Camera(float tilt) {
    Eigen::Matrix4f m = Eigen::Matrix4f::Zero();
    m << 0.8F, 0, tilt, 0, tilt, 0, -0.8F, 0, 0, 0.5F, 0, 0, 0, 0, 0, 1;
    return m;
  }

  // Fills the framebuffer with `color`.
  void Fill(const Color& color) const {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(color[0], color[1], color[2], color[3]);
    glClear(GL_COLOR_BUFFER_BIT);
  }

  // The lines drawn straight into the area, over `background`.
  void DrawDirectly(const Eigen::Matrix4f& camera, const Color& background, int x, int y, int w,
                    int h) const {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glViewport(x, y, w, h);
    glScissor(x, y, w, h);
    glEnable(GL_SCISSOR_TEST);
    glClearColor(background[0], background[1], background[2], 1.0F);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_DEPTH_TEST);
    glUseProgram(lines_.id());
    glUniformMatrix4fv(lines_.Uniform("u_view_projection"), 1, GL_FALSE, camera.data());
    grid_->Draw();
    glDisable(GL_SCISSOR_TEST);
  }

  std::vector<uint8_t> Read() const {
    std::vector<uint8_t> pixels(static_cast<size_t>(kWidth) * kHeight * 4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, kWidth, kHeight, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    return pixels;
  }

  GLuint framebuffer_ = 0, color_ = 0;
  GlProgram lines_;
  std::unique_ptr<ColoredGeometry> grid_;
};

const Color kBackground(0.16F, 0.17F, 0.19F, 1.0F);
const Color kRed(1.0F, 0.0F, 0.0F, 1.0F);

TEST_F(GridImageTest, GivesThePixelsOfTheLinesDrawnDirectlyAndLeavesTheRestAlone) {
  const Eigen::Matrix4f camera = Camera(0.3F);
  Fill(kRed);
  DrawDirectly(camera, kBackground, 16, 8, 64, 48);
  const std::vector<uint8_t> direct = Read();
  Fill(kRed);
  GridImage image;
  image.Draw(lines_, *grid_, camera, kBackground, framebuffer_, 16, 8, 64, 48);
  glDisable(GL_SCISSOR_TEST);
  const std::vector<uint8_t> cached = Read();
  ASSERT_EQ(direct.size(), cached.size());
  int lit = 0;  // pixels of a line colour: the grid was drawn at all
  for (size_t p = 0; p < direct.size(); p += 4) {
    ASSERT_EQ(direct[p], cached[p]) << "pixel " << p / 4;
    ASSERT_EQ(direct[p + 1], cached[p + 1]) << "pixel " << p / 4;
    ASSERT_EQ(direct[p + 2], cached[p + 2]) << "pixel " << p / 4;
    lit += cached[p + 1] > 150 || (cached[p] > 150 && cached[p + 1] > 50) ? 1 : 0;
  }
  EXPECT_GT(lit, 200);
  // Outside the area: the red fill, untouched. Inside, where no line passes: the background.
  EXPECT_EQ(cached[0], 255);
  EXPECT_EQ(cached[1], 0);
  const size_t corner = (static_cast<size_t>(8) * kWidth + 16) * 4;  // the area's first pixel
  EXPECT_EQ(cached[corner], 41);                                     // 0.16 · 255, rounded
}

// A partial redraw copies a rectangle of the area only: inside it, the pixels of the whole copy;
// outside it, what was there.
TEST_F(GridImageTest, ARectangleOfTheAreaGetsThePixelsOfTheWholeCopyAndNothingElseChanges) {
  const Eigen::Matrix4f camera = Camera(0.3F);
  GridImage image;
  Fill(kRed);
  image.Draw(lines_, *grid_, camera, kBackground, framebuffer_, 16, 8, 64, 48);
  glDisable(GL_SCISSOR_TEST);
  const std::vector<uint8_t> whole = Read();
  Fill(kRed);
  image.Draw(lines_, *grid_, camera, kBackground, framebuffer_, 16, 8, 64, 48, 30, 20, 25, 17);
  glDisable(GL_SCISSOR_TEST);
  const std::vector<uint8_t> part = Read();
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const size_t p = (static_cast<size_t>(y) * kWidth + static_cast<size_t>(x)) * 4;
      const bool inside = x >= 30 && x < 55 && y >= 20 && y < 37;
      for (size_t c = 0; c < 3; ++c) {
        const uint8_t expected = inside ? whole[p + c] : (c == 0 ? 255 : 0);
        ASSERT_EQ(part[p + c], expected) << x << " " << y << " channel " << c;
      }
    }
  }
}

TEST_F(GridImageTest, RedrawsOnlyWhenTheCameraTheSizeOrTheBackgroundChanges) {
  GridImage image;
  const auto draw = [&](const Eigen::Matrix4f& camera, const Color& background, int w) {
    image.Draw(lines_, *grid_, camera, background, framebuffer_, 0, 0, w, 48);
  };
  draw(Camera(0.3F), kBackground, 64);
  EXPECT_EQ(image.redraws(), 1);
  draw(Camera(0.3F), kBackground, 64);
  draw(Camera(0.3F), kBackground, 64);
  EXPECT_EQ(image.redraws(), 1);
  draw(Camera(0.31F), kBackground, 64);
  EXPECT_EQ(image.redraws(), 2);
  draw(Camera(0.31F), kBackground, 80);
  EXPECT_EQ(image.redraws(), 3);
  draw(Camera(0.31F), kRed, 80);
  EXPECT_EQ(image.redraws(), 4);
  draw(Camera(0.31F), kRed, 80);
  EXPECT_EQ(image.redraws(), 4);
}

}  // namespace
}  // namespace marionette::render
