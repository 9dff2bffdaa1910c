#include "solver/config/case_fields.hpp"

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <type_traits>

namespace bubblebed {

std::string to_toml(const Case& c) {
  std::ostringstream out;
  for_each_case_field(c, [&](const char* name, const auto& v, const auto& help) {
    using T = std::decay_t<decltype(v)>;
    out << name << " = ";
    if constexpr (std::is_same_v<T, std::string>) {
      out << '"' << v << '"';
    } else if constexpr (std::is_floating_point_v<T>) {
      // shortest decimal that reads back as the same double
      char buf[32];
      for (int digits = 15; digits <= 17; ++digits) {
        std::snprintf(buf, sizeof buf, "%.*g", digits, v);
        if (std::strtod(buf, nullptr) == v) break;
      }
      out << buf;
    } else {
      out << v;
    }
    out << "  # " << help << "\n";
  });
  return out.str();
}

}  // namespace bubblebed
