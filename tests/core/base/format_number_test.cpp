#include "core/base/format_number.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <random>

namespace marionette {
namespace {

TEST(FormatNumber, WritesSeventeenSignificantDigits) {
  EXPECT_EQ(FormatNumber(0.1), "0.10000000000000001");
  EXPECT_EQ(FormatNumber(1.0), "1");
  EXPECT_EQ(FormatNumber(-1.0 / 3.0), "-0.33333333333333331");
  EXPECT_EQ(FormatNumber(2.5e-300), "2.5e-300");  // %g drops trailing zeros
}

TEST(FormatNumber, WritesNegativeZeroAsZero) {
  EXPECT_EQ(FormatNumber(-0.0), "0");
  EXPECT_EQ(FormatNumber(-1e-320), "-9.9998886718268301e-321");  // a denormal keeps its sign
}

TEST(FormatNumber, RoundTripsRandomDoubles) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> exponent(-300, 300);
  for (int i = 0; i < 10000; ++i) {
    const double value = (rng() % 2 ? -1 : 1) * std::pow(10.0, exponent(rng)) * 1.2345678901234567;
    EXPECT_EQ(std::strtod(FormatNumber(value).c_str(), nullptr), value);
  }
}

}  // namespace
}  // namespace marionette
