// LineTokens: whitespace-separated tokens with their 1-based lines.
#include "core/io/line_tokens.h"

#include <gtest/gtest.h>

namespace marionette::io {
namespace {

TEST(LineTokens, GivesEachTokenWithItsLine) {
  LineTokens tokens("3 2\n  0.5\t1\n\n-2 x\n");
  std::string_view token;
  int line = 0;
  ASSERT_TRUE(tokens.Next(&token, &line));
  EXPECT_EQ(token, "3");
  EXPECT_EQ(line, 1);
  EXPECT_EQ(tokens.RestOfLine(), (std::vector<std::string_view>{"2"}));
  EXPECT_EQ(tokens.PeekLine(), 2);
  ASSERT_TRUE(tokens.Next(&token, &line));
  EXPECT_EQ(token, "0.5");
  EXPECT_EQ(line, 2);
  ASSERT_TRUE(tokens.Next(&token, &line));
  EXPECT_EQ(token, "1");
  ASSERT_TRUE(tokens.Next(&token, &line));
  EXPECT_EQ(token, "-2");
  EXPECT_EQ(line, 4);  // the empty line 3 counted
  ASSERT_TRUE(tokens.Next(&token, &line));
  EXPECT_EQ(token, "x");
  EXPECT_FALSE(tokens.Next(&token, &line));
}

}  // namespace
}  // namespace marionette::io
