#include "core/view/typed_number.h"

#include <gtest/gtest.h>

namespace marionette::view {
namespace {

TEST(TypedNumber, ParsesWhatCanBeTyped) {
  EXPECT_EQ(ParseTypedNumber("-12.5"), -12.5);
  EXPECT_EQ(ParseTypedNumber("30"), 30.0);
  EXPECT_EQ(ParseTypedNumber("12."), 12.0);
  EXPECT_EQ(ParseTypedNumber(".5"), 0.5);
  EXPECT_EQ(ParseTypedNumber("-.25"), -0.25);
  EXPECT_EQ(ParseTypedNumber("007"), 7.0);
  // A sign or a point alone is a number being typed: 0 so far.
  EXPECT_EQ(ParseTypedNumber("-"), 0.0);
  EXPECT_EQ(ParseTypedNumber("."), 0.0);
  EXPECT_EQ(ParseTypedNumber("-."), 0.0);
}

TEST(TypedNumber, NothingForEmptyOrMalformedText) {
  EXPECT_EQ(ParseTypedNumber(""), std::nullopt);
  EXPECT_EQ(ParseTypedNumber("1.2.3"), std::nullopt);
  EXPECT_EQ(ParseTypedNumber("1-2"), std::nullopt);
  EXPECT_EQ(ParseTypedNumber("--1"), std::nullopt);
  EXPECT_EQ(ParseTypedNumber("+1"), std::nullopt);
  EXPECT_EQ(ParseTypedNumber("1e3"), std::nullopt);
  EXPECT_EQ(ParseTypedNumber("x"), std::nullopt);
  EXPECT_EQ(ParseTypedNumber(" 1"), std::nullopt);
}

TEST(TypedNumber, TypingDigitsAPointAndTheSign) {
  TypedNumber n;
  EXPECT_TRUE(n.empty());
  EXPECT_EQ(n.value(), std::nullopt);
  for (char c : std::string("12.5")) EXPECT_TRUE(n.Type(c));
  EXPECT_EQ(n.text(), "12.5");
  EXPECT_EQ(n.value(), 12.5);
  EXPECT_FALSE(n.Type('.'));  // one point only
  EXPECT_FALSE(n.Type('a'));
  EXPECT_EQ(n.text(), "12.5");
  EXPECT_TRUE(n.Type('-'));  // '-' toggles the sign wherever it is typed
  EXPECT_EQ(n.text(), "-12.5");
  EXPECT_EQ(n.value(), -12.5);
  EXPECT_TRUE(n.Type('-'));
  EXPECT_EQ(n.value(), 12.5);
}

TEST(TypedNumber, BackspaceRemovesTheLastCharacterThenTheSign) {
  TypedNumber n;
  for (char c : std::string("-30")) n.Type(c);
  EXPECT_EQ(n.value(), -30.0);
  n.Backspace();
  EXPECT_EQ(n.value(), -3.0);
  n.Backspace();
  EXPECT_EQ(n.text(), "-");
  EXPECT_EQ(n.value(), 0.0);
  n.Backspace();
  EXPECT_TRUE(n.empty());
  EXPECT_EQ(n.value(), std::nullopt);
  n.Backspace();  // nothing left: no change
  EXPECT_TRUE(n.empty());
  n.Type('4');
  n.Clear();
  EXPECT_TRUE(n.empty());
}

}  // namespace
}  // namespace marionette::view
