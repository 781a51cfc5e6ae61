#include "tracker/core/checked_number.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

namespace tracker {
namespace {

// Whole-text parse with from_chars: locale-independent, no blanks, no hex; one leading '+'.
template <class T>
bool parseWhole(const std::string& text, T& out) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+') {  // from_chars rejects it; "+5" is a fair input
    ++begin;
    if (begin != end && (*begin == '+' || *begin == '-')) return false;
  }
  if (begin == end) return false;
  const auto res = std::from_chars(begin, end, out);
  return res.ec == std::errc() && res.ptr == end;
}

std::string quoted(const std::string& text) {
  constexpr std::size_t kMaxShown = 40;
  return "\"" + (text.size() > kMaxShown ? text.substr(0, kMaxShown) + "..." : text) + "\"";
}

}  // namespace

std::string describeNumberRange(const Range& range) {
  const bool min_finite = std::isfinite(range.min), max_finite = std::isfinite(range.max);
  if (!min_finite && !max_finite) return "a finite number";
  return std::string("a number ") + (min_finite && max_finite ? "in " : "") + range.describe();
}

std::string describeIntegerRange(int64_t min, int64_t max) {
  return "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
}

std::string parseCheckedNumber(const std::string& text, const Range& range, double& out) {
  double v = 0.0;
  // from_chars reads "nan" and "inf"; contains() is false for both.
  if (!parseWhole(text, v) || !range.contains(v))
    return "expected " + describeNumberRange(range) + ", got " + quoted(text);
  out = v;
  return "";
}

std::string parseCheckedInteger(const std::string& text, int64_t min, int64_t max, int64_t& out) {
  int64_t v = 0;
  if (!parseWhole(text, v) || v < min || v > max)
    return "expected " + describeIntegerRange(min, max) + ", got " + quoted(text);
  out = v;
  return "";
}

}  // namespace tracker
