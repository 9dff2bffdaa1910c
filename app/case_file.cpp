#include "app/case_file.hpp"

#include <filesystem>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/case_options.hpp"

namespace bubblebed {

Case read_case_file(const std::string& path) {
  if (!std::filesystem::exists(path)) throw CaseFileError("cannot open " + path);
  Case c;
  CLI::App app;
  app.set_config("--case");
  app.allow_config_extras(CLI::config_extras_mode::error);
  add_case_options(app, c);
  std::vector<std::string> args = {path, "--case"};  // CLI11 takes them reversed
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    throw CaseFileError(describe_parse_error(e, path));
  }
  return c;
}

}  // namespace bubblebed
