#include "app/case_options.hpp"

#include <cerrno>
#include <cstdlib>
#include <type_traits>

#include "app/default_case.hpp"
#include "render/movie.hpp"
#include "render/output_fields.hpp"
#include "render/scenes.hpp"
#include "solver/config/case_fields.hpp"

namespace bubblebed {

namespace {

// The names of render's vocabulary, from its tables, after the help text.
std::string render_names(const std::string& option) {
  if (option == "output_fields") return " " + render::output_field_names();
  if (option == "frame_scenes") return " " + names_of(render::kScenes);
  if (option == "frame_colour") return " " + names_of(render::kParticleColours);
  if (option == "movie_formats") return " " + names_of(render::kMovieFormats);
  return "";
}

// An empty value (`friction =` in a case file, `--friction ""`) is an
// error naming the key: CLI11 would read it as 0 (issue 13).
const CLI::Validator kNotEmpty(
    [](std::string& value) {
      return value.empty() ? std::string(
                                 "an empty value (in the case file or on the command line): give "
                                 "a value, or leave the key out for its default")
                           : std::string();
    },
    "", "not empty");

// An unsigned key (pack_seed) takes the digits of a number that fits:
// CLI11 wrapped -1 to 2^64 - 1 and clamped 1e20 to it (issue 13's probe).
const CLI::Validator kUnsigned(
    [](std::string& value) {
      errno = 0;
      char* end = nullptr;
      const bool digits = !value.empty() && value.find_first_not_of("0123456789") == std::string::npos;
      if (digits) std::strtoull(value.c_str(), &end, 10);
      return digits && errno == 0 ? std::string()
                                  : "\"" + value + "\" is not an integer in [0, 2^64 - 1]";
    },
    "", "unsigned");

}  // namespace

void add_case_options(CLI::App& app, Case& c) {
  for_each_case_field(c, [&](const char* name, auto& field, const auto& help) {
    using T = std::decay_t<decltype(field)>;
    CLI::Option* o =
        app.add_option(std::string("--") + name, field, std::string(help) + render_names(name))
            ->capture_default_str()
            ->check(kNotEmpty)
            ->group("Case");
    if constexpr (std::is_integral_v<T> && std::is_unsigned_v<T>) o->check(kUnsigned);
  });
}

std::string describe_parse_error(const CLI::Error& e, const std::string& file) {
  const std::string prefix = "INI was not able to parse ";
  const std::string what = e.what();
  if (what.rfind(prefix, 0) == 0)
    return "unknown key '" + what.substr(prefix.size()) + "' in case file " + file +
           " (`bubblebed --help` lists the valid keys)";
  return "case file " + file + ": " + what;
}

const char* default_case_toml() { return kDefaultCaseToml; }

}  // namespace bubblebed
