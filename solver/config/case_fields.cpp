#include "solver/config/case_fields.hpp"

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <type_traits>

namespace bubblebed {

std::vector<std::string> split_list(const std::string& list) {
  std::vector<std::string> words;
  std::string word;
  for (char ch : list + ",") {
    if (ch == ',') {
      if (!word.empty()) words.push_back(word);
      word.clear();
    } else if (ch != ' ') {
      word += ch;
    }
  }
  return words;
}

bool output_field_selected(const Case& c, const std::string& name) {
  for (const std::string& w : split_list(c.output_fields))
    if (w == "all" || w == name) return true;
  return false;
}

std::string to_toml(const Case& c) {
  std::ostringstream out;
  for_each_case_field(c, [&](const char* name, const auto& v, const char* help) {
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
