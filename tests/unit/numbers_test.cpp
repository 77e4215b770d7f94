// Numbers as text (common/params/numbers.h): the C library's way, which the browser build takes, gives what
// std::to_chars and std::from_chars give, here where both exist.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "common/params/numbers.h"

using namespace cglab;

// Doubles of every kind: the parameters' kind of values (k / 10^n), any bit pattern (subnormals, 17 digits),
// and the edges (zeros, the largest, powers of ten where fixed and scientific change places).
TEST(Numbers, ShortestTextIsToCharsWithTheCLibrary) {
  std::vector<double> xs = {0, -0.0, 1, 100, 0.25, 1e6, 1e-5, 123456789012.0, 0.1, 1.0 / 3, 2.5e-300, 1e300,
                            5e-324, 1.7976931348623157e308, 1e21, 1e22, 1e23, 0.001, 12345.678, INFINITY, -INFINITY};
  std::mt19937_64 rng(1);
  for (int k = 0; k < 100000; ++k) {
    const uint64_t bits = rng();
    double x;
    std::memcpy(&x, &bits, sizeof x);
    if (std::isfinite(x)) xs.push_back(x);
    xs.push_back(double(int64_t(rng() % 2000001) - 1000000) / std::pow(10.0, double(rng() % 12)));
  }
  size_t differ = 0;
  for (double x : xs)
    if (shortestTextC(x) != shortestText(x) && ++differ <= 10)
      ADD_FAILURE() << x << ": to_chars " << shortestText(x) << ", C library " << shortestTextC(x);
  EXPECT_EQ(differ, 0u) << "of " << xs.size();
  EXPECT_EQ(shortestText(100), "100");
  EXPECT_EQ(shortestText(1e6), "1e+06");
  EXPECT_EQ(shortestText(0.25), "0.25");
}

TEST(Numbers, ParseNumberIsFromCharsWithTheCLibrary) {
  for (const char* text : {"1", "+1", "-1", "+-1", "--1", " 1", "1 ", "", "+", "-", ".5", "5.", "1e3", "1E3", "1e",
                           "inf", "-inf", "+inf", "nan", "infinity", "NaN", "nan(1)", "0x10", "1e400", "1e-400",
                           "abc", "1,2", "1.2.3", "e5", "-.5", "1e+5", "0.1", "2.5e-300", "123456789012345678901234"}) {
    SCOPED_TRACE(text);
    const std::optional<double> a = parseNumber(text), b = parseNumberC(text);
    ASSERT_EQ(a.has_value(), b.has_value());
    if (a) {
      EXPECT_TRUE(std::isnan(*a) ? std::isnan(*b) : *a == *b) << *a << " against " << *b;
    }
  }
  EXPECT_EQ(parseNumber("+0.25"), 0.25);
  EXPECT_FALSE(parseNumber("1e400"));
  EXPECT_FALSE(parseNumber(" 1"));
}
