// CLI11 glue for tracker/core/checked_number: numeric options of armor_tracker and aimloop
// are checked here (finite, in range, the whole text) so a bad value exits with status 2
// and a message naming the option and the accepted range, before any device is opened:
//   --imu-latency-ms: expected a number in [0, 1000], got "nan"
// Header-only: only the executables (which link CLI11) include it.
#pragma once

#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

#include "tracker/core/checked_number.hpp"

namespace tracker::cli {

// For a floating-point option; attach with Option::transform(). Help shows FLOAT:(0, 1000].
inline CLI::Validator number(const Range& range) {
  return CLI::Validator(
      [range](std::string& text) {
        double value = 0.0;
        return parseCheckedNumber(text, range, value);
      },
      range.describe());
}

// For an integer option; attach with Option::transform(). The accepted text is rewritten
// in plain decimal: CLI11's own conversion reads "010" as octal and "0x10" as hex.
inline CLI::Validator integer(int64_t min, int64_t max) {
  return CLI::Validator(
      [min, max](std::string& text) {
        int64_t value = 0;
        std::string problem = parseCheckedInteger(text, min, max, value);
        if (problem.empty()) text = std::to_string(value);
        return problem;
      },
      "[" + std::to_string(min) + ", " + std::to_string(max) + "]");
}

}  // namespace tracker::cli
