#include "app/cli/range_times.h"

#include <gtest/gtest.h>

namespace marionette::cli {
namespace {

std::vector<double> Times(const std::string& text) {
  Result<std::vector<double>> times = RangeTimes(text);
  EXPECT_TRUE(times.ok()) << text;
  return times.ok() ? *times : std::vector<double>{};
}

std::string Why(const std::string& text) {
  Result<std::vector<double>> times = RangeTimes(text);
  EXPECT_FALSE(times.ok()) << text;
  return times.ok() ? "" : times.error().message;
}

// Quarters of a second from 0 to 1 (both ends); a step that does not reach END stops before it;
// END on the grid ends the range exactly, whichever way k × STEP rounds; START = END is one
// sample.
TEST(RangeTimes, StepsFromStartToEnd) {
  EXPECT_EQ(Times("0:1:0.25"), (std::vector<double>{0, 0.25, 0.5, 0.75, 1}));
  const std::vector<double> thirds = Times("0:1:0.3");
  ASSERT_EQ(thirds.size(), 4u);
  EXPECT_DOUBLE_EQ(thirds[3], 0.9);
  EXPECT_EQ(Times("0:0.3:0.1").back(), 0.3);  // 3 × 0.1 overshoots 0.3 in double
  EXPECT_EQ(Times("0:0.9:0.3").back(), 0.9);  // 3 × 0.3 falls short of 0.9
  EXPECT_EQ(Times("0.1:1.0:0.3").back(), 1.0);
  EXPECT_EQ(Times("-1:-1:5"), (std::vector<double>{-1}));
  EXPECT_EQ(Times("0:10:0.001").size(), 10001u);
}

TEST(RangeTimes, BadRangesSayWhy) {
  for (const char* text : {"0:1", "0:1:0.1:2", "a:1:0.1", "0::0.1", "0:1:inf", ""}) {
    EXPECT_EQ(Why(text), "not START:END:STEP (three finite numbers of seconds)") << text;
  }
  EXPECT_EQ(Why("0:1:0"), "STEP must be positive");
  EXPECT_EQ(Why("0:1:-0.5"), "STEP must be positive");
  EXPECT_EQ(Why("2:1:0.5"), "END is before START");
  EXPECT_EQ(Why("0:100000:0.001"), "more than 10000000 samples");
}

}  // namespace
}  // namespace marionette::cli
