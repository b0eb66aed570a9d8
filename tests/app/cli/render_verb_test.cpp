// `marionette render` run as a real process: images of the default character, and its errors.
// The drawing tests need a display (scripts/test.sh starts Xvfb) and skip without one.
#include <gtest/gtest.h>
#include <stb/stb_image.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "app/ui/default_character_path.h"
#include "core/io/gltf_writer.h"
#include "tests/support/gltf_scenes.h"
#include "tests/support/png_image.h"
#include "tests/support/run_command.h"
#include "tests/support/test_data.h"

namespace marionette::cli {
namespace {

bool HasDisplay() {
  const char* display = std::getenv("DISPLAY");
  return display != nullptr && display[0] != '\0';
}

using testing::Image;
using testing::ReadPng;

// Renders the default character with `options`; the PNG read back.
Image Render(const std::string& options, const std::string& name) {
  const std::string out = testing::MakeTempDir("render") + "/" + name + ".png";
  const testing::CommandResult result = testing::RunMarionette(
      "render '" + app::DefaultCharacterPath() + "' " + options + " -o '" + out + "'");
  EXPECT_EQ(result.exit_code, 0) << result.err;
  return ReadPng(out);
}

// Pixels that differ from the top-left corner's (the background) by more than 8 levels.
double CoveredFraction(const Image& image) {
  int covered = 0;
  for (size_t p = 0; p + 2 < image.rgb.size(); p += 3) {
    int difference = 0;
    for (int c = 0; c < 3; ++c) difference += std::abs(image.rgb[p + c] - image.rgb[c]);
    covered += difference > 8 ? 1 : 0;
  }
  return static_cast<double>(covered) / (image.width * image.height);
}

TEST(RenderVerb, DefaultCharacterFillsAPlausibleSilhouette) {
  if (!HasDisplay()) GTEST_SKIP() << "no display (scripts/test.sh starts Xvfb)";
  const Image image = Render("--size 320x400 --no-grid", "rest");
  ASSERT_EQ(image.width, 320);
  ASSERT_EQ(image.height, 400);
  // Framed to fit (its bounding sphere in the view), the standing A-pose figure with its arms out
  // covers about 8% of a portrait image (measured 8.02%): thin limbs, empty space between the
  // arms and the body. Blank would be 0%, a mesh filling the view 100%, the figure at half the
  // size about 2%; 5% to 13% leaves about 40% of the measured value either way.
  const double covered = CoveredFraction(image);
  EXPECT_GT(covered, 0.05);
  EXPECT_LT(covered, 0.13);
  std::printf("silhouette covers %.2f%% of the image\n", 100 * covered);
}

// -o - writes the same PNG to standard output, as eval and ik write their JSON.
TEST(RenderVerb, DashWritesThePngToStandardOutput) {
  if (!HasDisplay()) GTEST_SKIP() << "no display (scripts/test.sh starts Xvfb)";
  const testing::CommandResult result = testing::RunMarionette(
      "render '" + app::DefaultCharacterPath() + "' --size 64x48 --no-grid -o -");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  ASSERT_GT(result.out.size(), 8u);
  EXPECT_EQ(result.out.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  int width = 0, height = 0, channels = 0;
  unsigned char* pixels =
      stbi_load_from_memory(reinterpret_cast<const unsigned char*>(result.out.data()),
                            static_cast<int>(result.out.size()), &width, &height, &channels, 3);
  ASSERT_NE(pixels, nullptr);
  stbi_image_free(pixels);
  EXPECT_EQ(width, 64);
  EXPECT_EQ(height, 48);
}

TEST(RenderVerb, ADifferentPoseGivesADifferentImage) {
  if (!HasDisplay()) GTEST_SKIP() << "no display (scripts/test.sh starts Xvfb)";
  const Image rest = Render("--size 320x400 --no-grid --camera 0,0,4", "t0");
  const Image wave = Render("--size 320x400 --no-grid --camera 0,0,4 --time 1.4", "t14");
  const Image again = Render("--size 320x400 --no-grid --camera 0,0,4", "t0-again");
  ASSERT_EQ(rest.rgb.size(), wave.rgb.size());
  int changed = 0;
  for (size_t p = 0; p < rest.rgb.size(); p += 3) {
    const bool differs = rest.rgb[p] != wave.rgb[p] || rest.rgb[p + 1] != wave.rgb[p + 1] ||
                         rest.rgb[p + 2] != wave.rgb[p + 2];
    changed += differs ? 1 : 0;
  }
  // The raised arm, the turned head and the leaning chest change about 20% of the pixels
  // (measured 19.6%); at least 5% must.
  EXPECT_GT(changed, rest.width * rest.height / 20);
  std::printf("the wave at 1.4 s changes %.1f%% of the pixels\n",
              100.0 * changed / (rest.width * rest.height));
  EXPECT_EQ(rest.rgb, again.rgb);  // and the same pose draws the same image
}

// The RGB of pixel (x, y), row 0 at the top.
std::array<int, 3> Pixel(const Image& image, int x, int y) {
  const size_t p = (static_cast<size_t>(y) * static_cast<size_t>(image.width) + x) * 3;
  return {image.rgb[p], image.rgb[p + 1], image.rgb[p + 2]};
}

// The textured quad seen face on: each quarter shows its texel's colour (lit, so darker, but the
// hue is the texel's); --plain draws all four in the one plain (clay) colour.
TEST(RenderVerb, ATexturedMeshIsDrawnWithItsTextureAndPlainOnRequest) {
  if (!HasDisplay()) GTEST_SKIP() << "no display (scripts/test.sh starts Xvfb)";
  const std::string dir = testing::MakeTempDir("render");
  ASSERT_TRUE(io::WriteGltf(testing::TexturedQuadScene(), dir + "/quad.glb").ok());
  const auto render = [&](const std::string& options) {
    const std::string out = dir + "/quad.png";
    const testing::CommandResult result = testing::RunMarionette(
        "render '" + dir + "/quad.glb' --size 200x200 --camera 0,0 --no-grid " + options + " -o '" +
        out + "'");
    EXPECT_EQ(result.exit_code, 0) << result.err;
    return ReadPng(out);
  };
  const Image textured = render("");
  ASSERT_EQ(textured.width, 200);
  // Framed to fit its bounding sphere (radius √2), the quad spans about 70% of the view: the
  // quarters' centres are about 35 pixels from the image's centre; 30 stays inside them.
  const std::array<int, 3> red = Pixel(textured, 70, 70), green = Pixel(textured, 130, 70),
                           blue = Pixel(textured, 70, 130), white = Pixel(textured, 130, 130);
  std::printf("red %d %d %d, green %d %d %d, blue %d %d %d, white %d %d %d\n", red[0], red[1],
              red[2], green[0], green[1], green[2], blue[0], blue[1], blue[2], white[0], white[1],
              white[2]);
  // Each quarter's texel channel bright, the others dark (measured 232, 62, 62 and alike: the
  // bilinear filter blends in a few percent of the neighbouring texels, which the display gamma
  // lifts).
  const auto expect_hue = [](const std::array<int, 3>& pixel, int channel) {
    for (int c = 0; c < 3; ++c) {
      if (c == channel) {
        EXPECT_GT(pixel[c], 180);
      } else {
        EXPECT_LT(pixel[c], 100);
      }
    }
  };
  expect_hue(red, 0);
  expect_hue(green, 1);
  expect_hue(blue, 2);
  EXPECT_GT(std::min({white[0], white[1], white[2]}), 100);
  const Image plain = render("--plain");
  const std::array<int, 3> a = Pixel(plain, 70, 70), b = Pixel(plain, 130, 130);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(a[c], b[c], 12);  // one colour (the light's direction to the eye varies a little)
  }
  EXPECT_GT(a[1], red[1] + 50);  // not the red texel
}

TEST(RenderVerb, WithoutADisplaySaysItNeedsOne) {
  const std::string out = testing::MakeTempDir("render") + "/none.png";
  const testing::CommandResult result =
      testing::RunMarionette("render '" + app::DefaultCharacterPath() + "' -o '" + out + "'",
                             /*environment=*/"env -u DISPLAY -u WAYLAND_DISPLAY");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("needs a display"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("Xvfb"), std::string::npos) << result.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(RenderVerb, BadArgumentsExit2WithAReason) {
  const std::string input = "'" + app::DefaultCharacterPath() + "'";
  const testing::CommandResult size =
      testing::RunMarionette("render " + input + " --size 12 -o x.png");
  EXPECT_EQ(size.exit_code, 2);
  EXPECT_NE(size.err.find("--size 12: expected WxH"), std::string::npos) << size.err;
  const testing::CommandResult heat =
      testing::RunMarionette("render " + input + " --heat tail -o x.png");
  EXPECT_EQ(heat.exit_code, 2);
  EXPECT_NE(heat.err.find("--heat tail: no such bone"), std::string::npos) << heat.err;
  const testing::CommandResult output = testing::RunMarionette("render " + input);
  EXPECT_EQ(output.exit_code, 2);
  EXPECT_NE(output.err.find("missing -o OUT.png"), std::string::npos) << output.err;
}

}  // namespace
}  // namespace marionette::cli
