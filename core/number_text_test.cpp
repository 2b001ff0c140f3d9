#include "core/number_text.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <random>

namespace wc {
namespace {

double read_back(const std::string& s) {
  double v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  EXPECT_EQ(r.ec, std::errc()) << s;
  EXPECT_EQ(r.ptr, s.data() + s.size()) << s;
  return v;
}

TEST(NumberText, ShortestFormsOfTypicalValues) {
  EXPECT_EQ(number_text(0), "0");
  EXPECT_EQ(number_text(-0.0), "0");
  EXPECT_EQ(number_text(25), "25");
  EXPECT_EQ(number_text(-3), "-3");
  EXPECT_EQ(number_text(29.97), "29.97");
  EXPECT_EQ(number_text(0.5), "0.5");
  EXPECT_EQ(number_text(1e-3), "0.001");
  EXPECT_EQ(number_text(32768), "32768");
  EXPECT_EQ(number_text(1e6), "1000000");          // ostream's 6 digits: "1e+06"
  EXPECT_EQ(number_text(123456789), "123456789");  // ostream: "1.23457e+08"
  EXPECT_EQ(number_text(30000.0 / 1001), "29.97002997002997");
  EXPECT_EQ(number_text(1e-7), "1e-07");  // std::to_string: "0.000000"
  EXPECT_EQ(number_text(1e20), "1e+20");
  EXPECT_EQ(number_text(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(number_text(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(number_text(std::nan("")), "nan");
}

// The claim: the text reads back as exactly the same double, for any finite value.
TEST(NumberText, EveryFiniteValueReadsBackExactly) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(-1, 1);
  std::uniform_int_distribution<int> exponent(-300, 300);
  for (int i = 0; i < 20000; ++i) {
    const double v = std::ldexp(mantissa(rng), exponent(rng));
    EXPECT_EQ(read_back(number_text(v)), v) << number_text(v);
  }
  for (double v : {std::numeric_limits<double>::max(), std::numeric_limits<double>::min(),
                   std::numeric_limits<double>::denorm_min(), 9007199254740991.0,
                   9007199254740992.0, 0.1 + 0.2, 1.0 / 3})
    EXPECT_EQ(read_back(number_text(v)), v) << number_text(v);
}

// Whole numbers below 2^53 print as integers, digit for digit.
TEST(NumberText, WholeNumbersHaveNoExponentOrPoint) {
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<long long> n(-(1LL << 53) + 1, (1LL << 53) - 1);
  for (int i = 0; i < 2000; ++i) {
    const long long k = n(rng);
    EXPECT_EQ(number_text(double(k)), std::to_string(k));
  }
}

}  // namespace
}  // namespace wc
