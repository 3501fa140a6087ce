#include "sim/io/number_text.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/units.h"

namespace brisa {
namespace {

TEST(YamlNumberText, ParsesDecimalAndScientificOnly) {
  double x = 0.0;
  EXPECT_EQ(parse_double("12", x), NumberText::ok);
  EXPECT_EQ(x, 12.0);
  EXPECT_EQ(parse_double("+1.5e-3", x), NumberText::ok);
  EXPECT_EQ(x, 1.5e-3);
  EXPECT_EQ(parse_double("-.5", x), NumberText::ok);
  EXPECT_EQ(x, -0.5);
  EXPECT_EQ(parse_double("12 kn", x), NumberText::not_a_number);
  EXPECT_EQ(parse_double("", x), NumberText::not_a_number);
  EXPECT_EQ(parse_double("0x10", x), NumberText::not_a_number);
  EXPECT_EQ(parse_double(".inf", x), NumberText::not_finite);
  EXPECT_EQ(parse_double("-.Inf", x), NumberText::not_finite);
  EXPECT_EQ(parse_double(".nan", x), NumberText::not_finite);
  EXPECT_EQ(parse_double("nan", x), NumberText::not_finite);
  EXPECT_EQ(parse_double("1e999", x), NumberText::not_finite);
  EXPECT_EQ(parse_double("-1e999", x), NumberText::not_finite);
  // below the smallest double: about 0, not "not finite" (as it was reported)
  EXPECT_EQ(parse_double("1e-400", x), NumberText::ok);
  EXPECT_EQ(x, 0.0);
  EXPECT_EQ(parse_double("-1e-400", x), NumberText::ok);
  EXPECT_EQ(x, 0.0);
  EXPECT_TRUE(std::signbit(x));
  EXPECT_EQ(parse_double("3e-320", x), NumberText::ok);  // a subnormal
  EXPECT_GT(x, 0.0);
}

TEST(YamlNumberText, ParsesIntegers) {
  std::int64_t i = 0;
  EXPECT_EQ(parse_int64("-5", i), NumberText::ok);
  EXPECT_EQ(i, -5);
  EXPECT_EQ(parse_int64("+7", i), NumberText::ok);
  EXPECT_EQ(parse_int64("2.0", i), NumberText::not_a_number);
  EXPECT_EQ(parse_int64("99999999999999999999", i), NumberText::out_of_range);
  std::uint64_t u = 0;
  EXPECT_EQ(parse_uint64("18446744073709551615", u), NumberText::ok);
  EXPECT_EQ(u, 18446744073709551615ULL);
  EXPECT_EQ(parse_uint64("-1", u), NumberText::out_of_range);
}

TEST(YamlNumberText, FormatsTheShortestRoundTrip) {
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(120.0), "120");
  EXPECT_EQ(format_number(-0.0), "-0");
  for (double x : {0.1, 1.0 / 3.0, kPi, 6.02e23, -1e-300, 5e-324}) {
    double y = 0.0;
    ASSERT_EQ(parse_double(format_number(x), y), NumberText::ok);
    EXPECT_EQ(y, x);
  }
}

TEST(YamlNumberText, FindsTheDegreesThatConvertBackExactly) {
  auto to_rad = [](double d) { return deg2rad(d); };
  for (double d : {270.0, 45.0, -20.0, 33.3, 359.99999, 0.1, -725.123456789}) {
    const double rad = deg2rad(d);
    const double back = shortest_preimage(rad, rad2deg(rad), to_rad);
    EXPECT_EQ(deg2rad(back), rad) << d;
    EXPECT_EQ(back, d) << d;  // the value the user wrote, not 270.00000000000006
  }
}

}  // namespace
}  // namespace brisa
