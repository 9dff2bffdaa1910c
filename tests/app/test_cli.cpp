// Bad input gets a clear error naming the option and its allowed range, and
// a non-zero exit; the shipped default case file equals the built-in
// defaults.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/case_options.hpp"
#include "app/cli.hpp"
#include "solver/config/case_fields.hpp"

using namespace bubblebed;

namespace {

struct Outcome {
  int code;
  std::string err;
};

Outcome run(std::vector<std::string> args) {
  args.insert(args.begin(), "bubblebed");
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const int code = run_cli(static_cast<int>(argv.size()), argv.data(), out, err);
  return {code, err.str()};
}

void expect_error(const std::vector<std::string>& args, const std::vector<std::string>& parts) {
  const Outcome o = run(args);
  EXPECT_EQ(o.code, 2) << o.err;
  for (const auto& part : parts) EXPECT_NE(o.err.find(part), std::string::npos)
      << "message \"" << o.err << "\" lacks \"" << part << "\"";
}

}  // namespace

TEST(CliErrors, NonPositiveDiameterDensityStiffness) {
  expect_error({"pack", "--particle_diameter", "-1e-3"}, {"particle_diameter = -0.001", "> 0", "[m]"});
  expect_error({"pack", "--particle_diameter", "0"}, {"particle_diameter = 0", "> 0"});
  expect_error({"pack", "--particle_density", "0"}, {"particle_density = 0", "> 0", "kg/m3"});
  expect_error({"pack", "--particle_density", "-1150"}, {"particle_density = -1150", "> 0"});
  expect_error({"pack", "--spring_stiffness", "0"}, {"spring_stiffness = 0", "> 0", "N/m"});
  expect_error({"pack", "--spring_stiffness", "-200"}, {"spring_stiffness = -200", "> 0"});
}

TEST(CliErrors, RestitutionOutsideZeroOneAndNegativeFriction) {
  expect_error({"pack", "--restitution", "0"}, {"restitution = 0", "in (0, 1]"});
  expect_error({"pack", "--restitution", "1.2"}, {"restitution = 1.2", "in (0, 1]"});
  expect_error({"pack", "--restitution", "-0.5"}, {"restitution = -0.5", "in (0, 1]"});
  expect_error({"pack", "--friction", "-0.1"}, {"friction = -0.1", ">= 0"});
}

// Values whose step counts or kernel cells would not fit an int (UBSan's
// float-cast-overflow found the substep count: issue 9).
TEST(CliErrors, StepCountsAndKernelCellsOutOfRange) {
  expect_error({"pack", "--cfd_dt", "1e-3", "--dem_dt", "1e-300"},
               {"dem_dt = 1e-300", ">= cfd_dt / 10000 = 1e-07", "at most 10000 DEM substeps"});
  expect_error({"run", "--end_time", "1e300"}, {"end_time = 1e+300", "<= 1e+10 cfd_dt = 500000"});
  // the kernel support 3 l between the contact distance 1.5 d_p and H
  // = 0.5 m: l in [0.5, 0.5 / (3 x 1.545e-3)] = [0.5, 107.875] d_p
  expect_error({"run", "--kernel_length", "1e-300"}, {"kernel_length = 1e-300", "[0.5, 107.875]"});
  expect_error({"run", "--kernel_length", "0.4"}, {"kernel_length = 0.4", "[0.5, 107.875]"});
  expect_error({"run", "--kernel_length", "108"}, {"kernel_length = 108", "[0.5, 107.875]"});
}

TEST(CliErrors, MoreParticlesThanFit) {
  expect_error({"pack", "--particle_count", "50000"},
               {"particle_count = 50000", "at most 11759 particles", "0.09 m x 0.5 m"});
}

TEST(CliErrors, DemStepAboveTenthOfContactTime) {
  // t_c = pi / sqrt(k/m_eff - (eta/2 m_eff)^2) = 2.3421e-4 s for the default
  // pair (k_n = 200 N/m, m_eff = m/2 = 1.1103e-6 kg, e = 0.9).
  expect_error({"pack", "--dem_dt", "3e-5"}, {"dem_dt = 3e-05", "t_c/10 = 2.3421e-05", "t_c = 0.00023421"});
}

TEST(CliErrors, UnknownKeyInCaseFile) {
  const std::string path = "unknown_key.toml";
  std::ofstream(path) << "friction = 0.2\nparticle_diamter = 1e-3\n";
  expect_error({"pack", path}, {"unknown key 'particle_diamter'", path});
  expect_error({"--case", path, "pack"}, {"unknown key 'particle_diamter'"});
}

// Issue 13: an empty value was read as 0 (a bed without gravity or
// friction, without a word). Every key of the case, in a case file and on
// the command line, is refused naming the key.
TEST(CliErrors, AnEmptyValueOfAnyKeyIsAnErrorNamingTheKey) {
  Case c;
  int keys = 0;
  for_each_case_field(c, [&](const char* name, auto&, const auto&) {
    ++keys;
    const std::string path = "empty_value.toml";
    std::ofstream(path) << "friction = 0.2\n" << name << " =\n";
    expect_error({"case", path, "--resolved"}, {std::string("--") + name + ": an empty value"});
    expect_error({"case", "--resolved", std::string("--") + name, ""},
                 {std::string("--") + name + ": an empty value"});
  });
  EXPECT_GT(keys, 50);  // every key of the case (59 today)
}

// Issue 13's probe of malformed files (scripts/bad_inputs.sh): an unsigned
// key wrapped -1 to 2^64 - 1 and clamped 1e20 to it, silently.
TEST(CliErrors, AnUnsignedKeyRefusesANegativeOrTooLargeNumber) {
  expect_error({"case", "--resolved", "--pack_seed", "-1"}, {"--pack_seed", "\"-1\" is not an integer in [0, 2^64 - 1]"});
  expect_error({"case", "--resolved", "--pack_seed", "99999999999999999999"},
               {"--pack_seed", "is not an integer in [0, 2^64 - 1]"});
  expect_error({"case", "--resolved", "--pack_seed", "1.5"}, {"--pack_seed"});
  EXPECT_EQ(run({"case", "--resolved", "--pack_seed", "18446744073709551615"}).code, 0);
}

// Issue 13: a limit is finite; inf would be "never give up".
TEST(CliErrors, AnInfiniteOrNanPackingLimitIsRefused) {
  expect_error({"pack", "--pack_max_time", "inf"}, {"pack_max_time = inf", "> pack_min_time and finite"});
  expect_error({"pack", "--pack_max_time", "nan"}, {"pack_max_time = nan", "> pack_min_time and finite"});
  expect_error({"run", "--end_time", "inf"}, {"end_time = inf"});
}

TEST(CliErrors, UnknownOptionAndMissingSubcommand) {
  EXPECT_EQ(run({"pack", "--frictoin", "0.2"}).code, 2);
  EXPECT_EQ(run({}).code, 2);
}

// The case file shipped in cases/ (embedded in the binary) gives exactly the
// built-in defaults, which are the paper's (MODEL.md section 1).
TEST(DefaultCase, ShippedFileEqualsBuiltInDefaults) {
  Case from_file, built_in;
  CLI::App a;
  add_case_options(a, from_file);
  a.allow_config_extras(CLI::config_extras_mode::error);
  std::istringstream toml(default_case_toml());
  a.parse_from_stream(toml);
  EXPECT_EQ(to_toml(from_file), to_toml(built_in));
  EXPECT_EQ(from_file.particle_count, 4080);
  EXPECT_DOUBLE_EQ(from_file.particle_diameter, 1.545e-3);
  EXPECT_DOUBLE_EQ(from_file.inlet_velocity, 0.9);
  // and the text in the binary is the shipped file
  std::ifstream shipped(std::string(BUBBLEBED_SOURCE_DIR) + "/cases/vanwachem2001.toml");
  std::stringstream text;
  text << shipped.rdbuf();
  EXPECT_EQ(text.str(), default_case_toml());
}

// Precedence: built-in default < case file < command line, wherever the
// options stand; the resolved case is printed in full.
TEST(CliCase, CommandLineOverridesCaseFileOverridesDefault) {
  const std::string path = "precedence.toml";
  std::ofstream(path) << "friction = 0.2\nrestitution = 0.8\n";
  const auto resolved = [](std::vector<std::string> args) {
    args.insert(args.begin(), "bubblebed");
    std::vector<const char*> argv;
    for (const auto& a : args) argv.push_back(a.c_str());
    std::ostringstream out, err;
    EXPECT_EQ(run_cli(static_cast<int>(argv.size()), argv.data(), out, err), 0) << err.str();
    return out.str();
  };
  const std::string a = resolved({"case", "--resolved", path, "--friction", "0.7"});
  EXPECT_NE(a.find("\nfriction = 0.7 "), std::string::npos) << a;
  EXPECT_NE(a.find("\nrestitution = 0.8 "), std::string::npos) << a;
  EXPECT_NE(a.find("\nparticle_count = 4080 "), std::string::npos) << a;
  const std::string b = resolved({"--friction", "0.7", "case", "--resolved", "--case", path});
  EXPECT_NE(b.find("\nfriction = 0.7 "), std::string::npos) << b;
  const std::string help = resolved({"pack", "--help"});
  EXPECT_NE(help.find("--particle_diameter"), std::string::npos);
  EXPECT_NE(help.find("particle diameter d_p [m]"), std::string::npos);
}
