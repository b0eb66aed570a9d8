#include "core/image/decode_image.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/image/encode_png.h"

namespace marionette::image {
namespace {

std::vector<uint8_t> Bytes(const std::string& s) { return {s.begin(), s.end()}; }

// A 2 × 2 PNG comes back texel for texel: the top row first, alpha kept.
TEST(DecodeImage, APngComesBackTexelForTexel) {
  const std::vector<uint8_t> rgba = {255, 0, 0,   255, 0,  255, 0,  128,  // top row: red, green
                                     0,   0, 255, 255, 10, 20,  30, 0};   // bottom: blue, dark
  const Result<RgbaImage> image = DecodeImage(Bytes(EncodePng(2, 2, rgba)), "test.png");
  ASSERT_TRUE(image.ok()) << image.error().message;
  EXPECT_EQ(image->width, 2);
  EXPECT_EQ(image->height, 2);
  EXPECT_EQ(image->pixels, rgba);
}

TEST(DecodeImage, BytesThatAreNoImageAreAnErrorNamingWhere) {
  const Result<RgbaImage> garbage = DecodeImage(Bytes("not an image at all"), "Fox.glb: images[0]");
  ASSERT_FALSE(garbage.ok());
  EXPECT_EQ(garbage.error().message.rfind("Fox.glb: images[0]: cannot decode the image (", 0), 0u)
      << garbage.error().message;
  const Result<RgbaImage> empty = DecodeImage({}, "a.png");
  ASSERT_FALSE(empty.ok());
  EXPECT_EQ(empty.error().message, "a.png: the image is empty (0 bytes)");
  // A PNG cut short after its header: stb_image reads the size, then fails on the data.
  std::string cut = EncodePng(2, 2, std::vector<uint8_t>(16, 7));
  cut.resize(40);
  EXPECT_FALSE(DecodeImage(Bytes(cut), "cut.png").ok());
}

}  // namespace
}  // namespace marionette::image
