// Exact number text: the shortest decimal that reads back as the same double.
#include "oasis/base/number_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>

namespace oasis {
namespace {

TEST(NumberTextTest, ExactNumberReadsBackAsTheSameDouble) {
  for (double value : {0.6, 0.1 + 0.2, 1.0 / 3.0, -2.5e-7, std::numeric_limits<double>::max(),
                       std::numeric_limits<double>::denorm_min()}) {
    const std::string text = ExactNumber(value);
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), value) << text;
  }
  EXPECT_EQ(ExactNumber(0.6), "0.6");  // shortest, not 17 digits
}

TEST(NumberTextTest, ListsJoinWithTheSeparator) {
  const double values[3] = {1.0, 0.5, -2.0};
  EXPECT_EQ(ExactNumberList(values, 3, ", "), "1, 0.5, -2");
  EXPECT_EQ(ExactNumberList(values, 1, ","), "1");
  EXPECT_EQ(ExactNumberList(values, 0, ","), "");
  std::string appended = "x";
  AppendExactNumbers(values, 2, &appended);
  EXPECT_EQ(appended, "x 1 0.5");
}

TEST(NumberTextTest, ParseNumberReadsTheWholeTextOrNothing) {
  EXPECT_EQ(ParseNumber("0.6"), 0.6);
  EXPECT_EQ(ParseNumber("+2.5"), 2.5);
  EXPECT_EQ(ParseNumber("-1e-3"), -1e-3);
  EXPECT_EQ(ParseNumber(ExactNumber(0.1 + 0.2)), 0.1 + 0.2);
  EXPECT_TRUE(std::isinf(*ParseNumber("inf")));
  EXPECT_TRUE(std::isnan(*ParseNumber("nan")));
  for (const char* bad : {"", "+", "+-1", "++1", "1.5x", " 1", "1 ", "0x10", "1,5"}) {
    EXPECT_FALSE(ParseNumber(bad).has_value()) << "'" << bad << "'";
  }
}

TEST(NumberTextTest, ParseIntegerReadsDecimalIntegersInRange) {
  EXPECT_EQ(ParseInteger("12"), 12);
  EXPECT_EQ(ParseInteger("+3"), 3);
  EXPECT_EQ(ParseInteger("-3"), -3);
  EXPECT_EQ(ParseInteger("2147483647"), 2147483647);
  for (const char* bad : {"", "1.0", "2147483648", "0x10", "1e3", "+-2"}) {
    EXPECT_FALSE(ParseInteger(bad).has_value()) << "'" << bad << "'";
  }
}

}  // namespace
}  // namespace oasis
