// Printable messages: controls and broken UTF-8 escaped, everything else unchanged.
#include "core/base/printable_text.h"

#include <gtest/gtest.h>

namespace marionette {
namespace {

TEST(PrintableText, KeepsAsciiAndWellFormedUtf8) {
  EXPECT_EQ(PrintableText("rig.json: fps: must be > 0 (got 0)"),
            "rig.json: fps: must be > 0 (got 0)");
  EXPECT_EQ(PrintableText("chain length must be ≥ 0, θ1 in °, 𝄞"),
            "chain length must be ≥ 0, θ1 in °, 𝄞");
  EXPECT_EQ(PrintableText(""), "");
}

TEST(PrintableText, EscapesControlBytes) {
  EXPECT_EQ(PrintableText(std::string("a\x1c"
                                      "b\tc\nd\x7f",
                                      8)),
            "a\\x1Cb\\x09c\\x0Ad\\x7F");
  EXPECT_EQ(PrintableText(std::string("\0x", 2)), "\\x00x");
  EXPECT_EQ(PrintableText("\x1b[31mred"), "\\x1B[31mred");  // no terminal escape sequence
}

TEST(PrintableText, EscapesBytesThatAreNotUtf8) {
  EXPECT_EQ(PrintableText("\xff\xfe"), "\\xFF\\xFE");
  EXPECT_EQ(PrintableText("\xc3"), "\\xC3");                             // a lead byte cut short
  EXPECT_EQ(PrintableText("\xc3(x"), "\\xC3(x");                         // a bad continuation
  EXPECT_EQ(PrintableText("\xc0\xaf"), "\\xC0\\xAF");                    // overlong "/"
  EXPECT_EQ(PrintableText("\xe0\x80\xaf"), "\\xE0\\x80\\xAF");           // overlong, 3 bytes
  EXPECT_EQ(PrintableText("\xed\xa0\x80"), "\\xED\\xA0\\x80");           // a surrogate
  EXPECT_EQ(PrintableText("\xf4\x90\x80\x80"), "\\xF4\\x90\\x80\\x80");  // above U+10FFFF
  EXPECT_EQ(PrintableText("\xc2\x9b"), "\\xC2\\x9B");  // U+009B, a C1 control (CSI)
  EXPECT_EQ(PrintableText("\x80ok"), "\\x80ok");       // a stray continuation byte
}

}  // namespace
}  // namespace marionette
