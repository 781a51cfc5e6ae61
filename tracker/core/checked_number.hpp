// Checked parsing of one number given as text (command-line options): the whole text must be
// a finite decimal number within a range. No blanks, hex, nan or inf, no trailing garbage.
// The problem text matches the config messages, e.g. `expected a number in (0, 1000], got "nan"`.
#pragma once

#include <cstdint>
#include <string>

#include "tracker/core/strict_yaml.hpp"

namespace tracker {

// "a number in (0, 1000]", "a number >= 0", "a finite number".
std::string describeNumberRange(const Range& range);
// "an integer in [1, 16384]".
std::string describeIntegerRange(int64_t min, int64_t max);

// Sets `out` and returns "" when all of `text` is a finite decimal number in `range`;
// otherwise leaves `out` alone and returns the problem ("expected ..., got \"text\"").
std::string parseCheckedNumber(const std::string& text, const Range& range, double& out);
// The same for a base-10 integer in [min, max] ("010" is ten, not octal).
std::string parseCheckedInteger(const std::string& text, int64_t min, int64_t max, int64_t& out);

}  // namespace tracker
