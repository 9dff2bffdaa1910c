#include "app/restart_case.hpp"

#include <algorithm>
#include <iterator>
#include <map>
#include <sstream>

#include "solver/config/case_fields.hpp"

namespace bubblebed {

const char* const kRestartChangeable[5] = {"end_time", "threads", "checkpoint_interval", "run_dir",
                                           "pack_file"};

namespace {

// key -> value of the lines "key = value  # help" of a to_toml text.
std::map<std::string, std::string> toml_values(const std::string& text) {
  std::map<std::string, std::string> values;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    const std::size_t eq = line.find(" = ");
    if (line.empty() || line[0] == '#' || eq == std::string::npos) continue;
    const std::size_t comment = line.find("  # ", eq + 3);
    values[line.substr(0, eq)] = line.substr(eq + 3, comment == std::string::npos
                                                         ? std::string::npos
                                                         : comment - eq - 3);
  }
  return values;
}

}  // namespace

std::vector<RestartDifference> restart_differences(const std::string& run_case_toml,
                                                   const Case& given) {
  const auto run = toml_values(run_case_toml), now = toml_values(to_toml(given)),
             defaults = toml_values(to_toml(Case{}));
  std::vector<RestartDifference> out;
  Case order;
  for_each_case_field(order, [&](const char* name, const auto&, const auto&) {
    const auto r = run.find(name);
    const std::string run_value = r == run.end() ? "(absent)" : r->second;
    const std::string given_value = now.at(name);
    // a key newer than the run's version, at its default: the run had it so
    if (run_value == given_value || (r == run.end() && given_value == defaults.at(name))) return;
    const bool free = std::find_if(std::begin(kRestartChangeable), std::end(kRestartChangeable),
                                   [&](const char* k) { return std::string(k) == name; }) !=
                      std::end(kRestartChangeable);
    out.push_back({name, run_value, given_value, free});
  });
  return out;
}

}  // namespace bubblebed
