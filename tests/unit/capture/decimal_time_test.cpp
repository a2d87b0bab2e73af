#include <gtest/gtest.h>

#include "kestrel/capture/decimal_time.hpp"

namespace kestrel::capture {
namespace {

TEST(DecimalTime, TumStampsParseExactly) {
  // As a double, 1305031102.160407 is 1305031102.1604070663... s: 66 ns off. Parsed as text, it is exact.
  EXPECT_EQ(parse_decimal_seconds_ns("1305031102.160407"), 1305031102160407000LL);
  EXPECT_EQ(parse_decimal_seconds_ns("1305031102.1"), 1305031102100000000LL);
  EXPECT_EQ(parse_decimal_seconds_ns("1305031102"), 1305031102000000000LL);
  EXPECT_EQ(parse_decimal_seconds_ns("1305031102."), 1305031102000000000LL);
  EXPECT_EQ(parse_decimal_seconds_ns(".5"), 500000000LL);
  EXPECT_EQ(parse_decimal_seconds_ns("0.000000001"), 1LL);
}

TEST(DecimalTime, SubNanosecondDigitsRoundHalfUp) {
  EXPECT_EQ(parse_decimal_seconds_ns("1.0000000014"), 1000000001LL);
  EXPECT_EQ(parse_decimal_seconds_ns("1.0000000015"), 1000000002LL);
  EXPECT_EQ(parse_decimal_seconds_ns("1.00000000149999"), 1000000001LL);
}

TEST(DecimalTime, RejectsWhatIsNotADecimal) {
  for (const char* bad : {"", ".", "abc", "1.2.3", "-1.0", "+1", "1e9", "1305031102,16", " 1", "123456789012.0"}) {
    EXPECT_FALSE(parse_decimal_seconds_ns(bad).has_value()) << "'" << bad << "'";
  }
}

TEST(DecimalTime, FormatsAsTumWrites) {
  EXPECT_EQ(format_decimal_seconds(1305031102160407000LL, 6), "1305031102.160407");
  EXPECT_EQ(format_decimal_seconds(1305031102160407999LL, 6), "1305031102.160407");  // truncated
  EXPECT_EQ(format_decimal_seconds(1000000001LL, 9), "1.000000001");
  EXPECT_EQ(format_decimal_seconds(42000000000LL, 0), "42");
  EXPECT_EQ(parse_decimal_seconds_ns(format_decimal_seconds(1699999999123456789LL, 9)), 1699999999123456789LL);
}

}  // namespace
}  // namespace kestrel::capture
