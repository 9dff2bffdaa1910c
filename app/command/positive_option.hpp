// The check of a command's option that takes a number above zero (a
// count, a time, a length): CLI11's PositiveNumber names its range as
// "0.000000 to 1.797...e308" written out in full, this one says "> 0".
#pragma once

#include <CLI/CLI.hpp>

#include <cstdlib>
#include <string>

namespace bubblebed {

inline const CLI::Validator kPositive(
    [](std::string& value) {
      char* end = nullptr;
      const double v = std::strtod(value.c_str(), &end);
      if (end == value.c_str() || *end != '\0') return "'" + value + "' is not a number";
      return v > 0.0 ? std::string() : "'" + value + "' is not > 0";
    },
    "> 0", "positive");

}  // namespace bubblebed
