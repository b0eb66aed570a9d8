#include "core/base/error_location.h"

#include <gtest/gtest.h>

namespace marionette {
namespace {

TEST(ErrorLocation, MessageNamesFileAndPlace) {
  EXPECT_EQ(MakeError("rig.json", "bones[3].rest_T", "not rigid").message,
            "rig.json: bones[3].rest_T: not rigid");
  EXPECT_EQ(MakeError("rig.json", "", "empty file").message, "rig.json: empty file");
}

TEST(ErrorLocation, LineColumnCountsNewlines) {
  EXPECT_EQ(LineColumnAt("ab\ncd\nef", 0), "line 1, column 1");
  EXPECT_EQ(LineColumnAt("ab\ncd\nef", 4), "line 2, column 2");
  EXPECT_EQ(LineColumnAt("ab\ncd\nef", 100), "line 3, column 3");
}

TEST(ErrorLocation, BaseNameDropsFolders) {
  EXPECT_EQ(BaseName("../shared/data/rig.json"), "rig.json");
  EXPECT_EQ(BaseName("rig.json"), "rig.json");
}

TEST(Result, HoldsValueOrError) {
  Result<int> good = 3;
  Result<int> bad = Error{"x: broken"};
  ASSERT_TRUE(good.ok());
  EXPECT_EQ(*good, 3);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message, "x: broken");
  Status fine;
  Status failed = Error{"y: no"};
  EXPECT_TRUE(fine.ok());
  EXPECT_FALSE(failed.ok());
  EXPECT_EQ(failed.error().message, "y: no");
}

}  // namespace
}  // namespace marionette
