// tracker/core/checked_number: the parser behind every numeric command-line option.
#include "tracker/core/checked_number.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

using tracker::parseCheckedInteger;
using tracker::parseCheckedNumber;
using tracker::Range;

// The problem text for `text` against `range`, "" when accepted.
std::string numberProblem(const std::string& text, const Range& range, double* value = nullptr) {
  double v = -12345.0;
  const std::string problem = parseCheckedNumber(text, range, v);
  if (value) *value = v;
  return problem;
}

TEST(CheckedNumber, AcceptsPlainDecimalsAndReadsTheirValue) {
  const Range any = Range::anyFinite();
  const struct {
    const char* text;
    double value;
  } cases[] = {{"5", 5.0},       {"-2.5", -2.5}, {"+7", 7.0}, {".5", 0.5},
               {"1e3", 1000.0},  {"1E-3", 1e-3}, {"0", 0.0},  {"010", 10.0},
               {"1e308", 1e308}, {"-0", 0.0},    {"3.", 3.0}, {"123456.75", 123456.75}};
  for (const auto& c : cases) {
    double v = 0.0;
    EXPECT_EQ(numberProblem(c.text, any, &v), "") << c.text;
    EXPECT_DOUBLE_EQ(v, c.value) << c.text;
  }
}

TEST(CheckedNumber, RejectsNonFiniteMalformedAndPartialText) {
  const Range any = Range::anyFinite();
  for (const char* bad :
       {"nan", "NaN", "-nan", "inf", "-inf", "+inf", "infinity", "1e400", "-1e400",
        "",    " ",   "5abc", "5 ",  " 5",   "\t5",  "5\n",      "0x10",  "0X1p3",
        "++5", "+-5", "+",    "-",   "1,5",  "1e",   "e5",       "5..0",  "abc"}) {
    double v = -12345.0;
    EXPECT_NE(numberProblem(bad, any, &v), "") << "\"" << bad << "\"";
    EXPECT_EQ(v, -12345.0) << "a rejected text leaves the output alone: \"" << bad << "\"";
  }
}

TEST(CheckedNumber, BoundsAreInclusiveOrExclusiveAsAsked) {
  EXPECT_EQ(numberProblem("0", Range::closed(0, 10)), "");
  EXPECT_EQ(numberProblem("10", Range::closed(0, 10)), "");
  EXPECT_NE(numberProblem("-0.001", Range::closed(0, 10)), "");
  EXPECT_NE(numberProblem("10.001", Range::closed(0, 10)), "");
  EXPECT_NE(numberProblem("0", Range::openMin(0, 10)), "");
  EXPECT_EQ(numberProblem("1e-9", Range::openMin(0, 10)), "");
  EXPECT_EQ(numberProblem("10", Range::openMin(0, 10)), "");
  EXPECT_NE(numberProblem("10", Range::openMax(0, 10)), "");
  EXPECT_EQ(numberProblem("0", Range::openMax(0, 10)), "");
  EXPECT_NE(numberProblem("0", Range::open(0, 10)), "");
  EXPECT_NE(numberProblem("10", Range::open(0, 10)), "");
  EXPECT_NE(numberProblem("-1", Range{0.0}), "") << "negative below a lower bound only";
  EXPECT_EQ(numberProblem("1e300", Range{0.0}), "");
}

TEST(CheckedNumber, ProblemNamesTheRangeAndTheText) {
  EXPECT_EQ(numberProblem("nan", Range::openMin(0, 1000)),
            "expected a number in (0, 1000], got \"nan\"");
  EXPECT_EQ(numberProblem("-1", Range{0.0}), "expected a number >= 0, got \"-1\"");
  EXPECT_EQ(numberProblem("inf", Range::anyFinite()), "expected a finite number, got \"inf\"");
}

TEST(CheckedInteger, AcceptsBase10WithinInclusiveBounds) {
  int64_t v = 0;
  EXPECT_EQ(parseCheckedInteger("16384", 1, 16384, v), "");
  EXPECT_EQ(v, 16384);
  EXPECT_EQ(parseCheckedInteger("1", 1, 16384, v), "");
  EXPECT_EQ(v, 1);
  EXPECT_EQ(parseCheckedInteger("010", 0, 100, v), "");
  EXPECT_EQ(v, 10) << "decimal, not octal";
  EXPECT_EQ(parseCheckedInteger("-1", -1, 255, v), "");
  EXPECT_EQ(v, -1);
  EXPECT_EQ(parseCheckedInteger("+3", 0, 10, v), "");
  EXPECT_EQ(v, 3);
}

TEST(CheckedInteger, RejectsOutOfRangeOverflowAndNonIntegers) {
  for (const char* bad : {"0", "16385", "-5", "9223372036854775808", "-9223372036854775809",
                          "99999999999999999999999", "1.5", "1e3", "nan", "inf", "", " 7", "7 ",
                          "7abc", "0x10", "++1"}) {
    int64_t v = -12345;
    EXPECT_NE(parseCheckedInteger(bad, 1, 16384, v), "") << "\"" << bad << "\"";
    EXPECT_EQ(v, -12345) << bad;
  }
  int64_t v = 0;
  EXPECT_EQ(parseCheckedInteger("1e400", 9600, 4000000, v),
            "expected an integer in [9600, 4000000], got \"1e400\"");
}

}  // namespace
