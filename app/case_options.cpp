#include "app/case_options.hpp"

#include "solver/config/case_fields.hpp"
#include "app/default_case.hpp"

namespace bubblebed {

void add_case_options(CLI::App& app, Case& c) {
  for_each_case_field(c, [&](const char* name, auto& field, const char* help) {
    app.add_option(std::string("--") + name, field, help)->capture_default_str()->group("Case");
  });
}

const char* default_case_toml() { return kDefaultCaseToml; }

}  // namespace bubblebed
