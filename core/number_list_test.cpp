// core/number_list.h: the comma lists of --roi and --rectify.
#include "core/number_list.h"

#include <gtest/gtest.h>

namespace wc {
namespace {

TEST(NumberList, IntegersOneByOne) {
  std::vector<int> v;
  ASSERT_TRUE(parse_int_list("10,10,48,32", v));
  EXPECT_EQ(v, (std::vector<int>{10, 10, 48, 32}));
  ASSERT_TRUE(parse_int_list("7", v));
  EXPECT_EQ(v, (std::vector<int>{7}));
  ASSERT_TRUE(parse_int_list("0,999999999", v));
  EXPECT_EQ(v, (std::vector<int>{0, 999999999}));
  for (const char* bad :
       {"", ",", "1,", ",1", "1,,2", "1,-2", "1, 2", "1,2x", "+1", "1.5", "1234567890", "a"})
    EXPECT_FALSE(parse_int_list(bad, v)) << bad;
}

TEST(NumberList, FiniteNumbers) {
  std::vector<double> v;
  ASSERT_TRUE(parse_number_list("1.5,-2,3e2,0", v));
  EXPECT_EQ(v, (std::vector<double>{1.5, -2, 300, 0}));
  for (const char* bad : {"", "1,", ",2", "1,,2", "1, 2", "nan", "1,inf", "1e999", "x", "2.0y"})
    EXPECT_FALSE(parse_number_list(bad, v)) << bad;
}

}  // namespace
}  // namespace wc
