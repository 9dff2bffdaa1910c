#include "case_fields.hpp"

#include <cstdio>
#include <sstream>
#include <type_traits>

namespace bubblebed {

std::string to_toml(const Case& c) {
  std::ostringstream out;
  for_each_case_field(c, [&](const char* name, const auto& v, const char* help) {
    using T = std::decay_t<decltype(v)>;
    out << name << " = ";
    if constexpr (std::is_same_v<T, std::string>) {
      out << '"' << v << '"';
    } else if constexpr (std::is_floating_point_v<T>) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.17g", v);
      out << buf;
    } else {
      out << v;
    }
    out << "  # " << help << "\n";
  });
  return out.str();
}

}  // namespace bubblebed
