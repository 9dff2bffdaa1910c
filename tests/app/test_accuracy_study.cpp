// `bubblebed study accuracy` on a small bed (100 particles, 0.02 m wide):
// the short-horizon table's columns, the errors falling as cfd_dt is
// refined (with the DEM substep held), and the chaos floor (the same run
// from a state moved by 1e-9 d_p) far below them at the shortest horizon.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <cmath>
#include <cstdlib>
#include <map>
#include "app/study/accuracy_ladder.hpp"
#include "app/case/case_file.hpp"
#include "app/cli.hpp"
#include "solver/config/case_toml.hpp"

using namespace bubblebed;
namespace fs = std::filesystem;

namespace {

int bubblebed_cli(std::vector<std::string> args, std::string& out, std::string& err) {
  args.insert(args.begin(), "bubblebed");
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  std::ostringstream o, e;
  const int code = run_cli(static_cast<int>(argv.size()), argv.data(), o, e);
  out = o.str();
  err = e.str();
  return code;
}

// The CSV's columns by header name, as numbers (text fields: NaN); fields
// in double quotes may hold spaces, none holds a comma.
std::map<std::string, std::vector<double>> read_columns(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> header;
  std::map<std::string, std::vector<double>> columns;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::stringstream s(line);
    for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
    if (header.empty()) {
      header = fields;
      continue;
    }
    for (std::size_t k = 0; k < header.size() && k < fields.size(); ++k) {
      char* end = nullptr;
      const double x = std::strtod(fields[k].c_str(), &end);
      columns[header[k]].push_back(end != fields[k].c_str() && *end == '\0' ? x : NAN);
    }
  }
  return columns;
}

}  // namespace

TEST(AccuracyStudy, ShortHorizonErrorsFallWithTheGasStepAndTheChaosFloorIsBelowThem) {
  fs::remove_all("accuracy_study");
  std::string out, err;
  const int code = bubblebed_cli(
      {"study", "accuracy", "--domain_width", "0.02", "--particle_count", "100", "--grid_nx", "4",
       "--pack_file", "accuracy_study/packed.bbck", "--threads", "1", "--study_dir",
       "accuracy_study", "--spin_up", "0.1", "--horizons", "0.002,0.005", "--rows",
       "reference,cfd_dt_5e-5,cfd_dt_1e-4,cfd_dt_2e-4,perturbed,default"},
      out, err);
  ASSERT_EQ(code, 0) << err;
  for (const char* f : {"short_horizon.csv", "short_horizon.md", "short_horizon_orders.md",
                        "short_horizon_pareto.png", "start.bbck"})
    EXPECT_TRUE(fs::exists(fs::path("accuracy_study") / f)) << f;
  const auto t = read_columns("accuracy_study/short_horizon.csv");
  for (const char* column :
       {"wall_s_per_s", "dem_s_per_s", "local_porosity_s_per_s", "grid_porosity_drag_s_per_s",
        "gas_s_per_s", "position_rms_dp_2ms", "gas_l2_2ms", "position_rms_dp_5ms", "gas_l2_5ms"})
    ASSERT_EQ(t.count(column), 1u) << column;
  // rows in the order asked: reference, 5e-5, 1e-4, 2e-4, perturbed, default
  const std::vector<double>& e = t.at("position_rms_dp_5ms");
  const std::vector<double>& g = t.at("gas_l2_5ms");
  ASSERT_EQ(e.size(), 6u);
  EXPECT_TRUE(std::isnan(e[0]));  // the reference against itself: not listed
  EXPECT_GT(e[1], 0.0);
  EXPECT_GT(e[2], e[1]);
  EXPECT_GT(e[3], e[2]);
  EXPECT_GT(g[3], g[1]);
  const std::vector<double>& e2 = t.at("position_rms_dp_2ms");
  EXPECT_LT(e2[4], 1e-3 * e2[1]) << "the chaos floor is not below the gas step's error";
  std::printf("  position RMS after 5 ms [d_p]: cfd_dt 5e-5 %.2e, 1e-4 %.2e, 2e-4 %.2e; "
              "perturbed by 1e-9 d_p: %.2e after 2 ms\n",
              e[1], e[2], e[3], e2[4]);
  fs::remove_all("accuracy_study");
}

// The long runs: two seeds of two rows on the small bed, their statistics
// table, and the reference against itself: each figure's error is 0 and
// each distribution's error (a seed against the mean of both) is exactly
// half the distance between the two seeds, the scatter, for the L1
// distance of the densities and the RMS difference of the profiles alike.
TEST(AccuracyStudy, StatisticsOfLongRunsAgainstTheReferencesSeedScatter) {
  fs::remove_all("accuracy_stats");
  std::string out, err;
  const int code = bubblebed_cli(
      {"study", "accuracy", "--domain_width", "0.02", "--particle_count", "100", "--grid_nx", "4",
       "--probe_height", "0.006", "--threads", "1", "--study_dir", "accuracy_stats", "--rows", "", "--statistics",
       "cfd_dt_2e-4", "--reference", "cfd_dt_1e-4", "--duration", "2.5", "--seeds", "1,2"},
      out, err);
  ASSERT_EQ(code, 0) << err;
  for (const char* f : {"statistics.csv", "statistics.md", "statistics_pareto.png",
                        "runs/cfd_dt_1e-4_s1/fields.pvd", "runs/cfd_dt_2e-4_s2/diagnostics.csv"})
    EXPECT_TRUE(fs::exists(fs::path("accuracy_stats") / f)) << f;
  const auto t = read_columns("accuracy_stats/statistics.csv");
  for (const char* figure : {"solids_mean", "solids_std", "solids_f_hz", "pressure_mean_pa",
                             "pressure_std_pa", "pressure_f_hz", "bed_mean_m", "bed_std_m",
                             "bed_f_hz", "solids_window_min", "pressure_window_range_pa",
                             "bed_window_min_m", "bed_window_max_m", "bed_window_range_m",
                             "solids_pdf_l1", "solids_profile_rms"}) {
    const std::string f = figure;
    ASSERT_EQ(t.count(f + "_error"), 1u) << f;
    ASSERT_EQ(t.at(f + "_error").size(), 2u);  // the reference first, then the row
    if (f.find("_window_") != std::string::npos) {  // 2.5 s: no whole window after 2 s
      EXPECT_TRUE(std::isnan(t.at(f + "_error")[1])) << f;
      continue;
    }
    EXPECT_GE(t.at(f + "_scatter")[0], 0.0) << f;
    if (f == "solids_pdf_l1" || f == "solids_profile_rms")
      EXPECT_NEAR(t.at(f + "_error")[0], 0.5 * t.at(f + "_scatter")[0],
                  1e-3 * t.at(f + "_scatter")[0] + 1e-12)
          << f;
    else
      EXPECT_EQ(t.at(f + "_error")[0], 0.0) << f;
    EXPECT_TRUE(std::isfinite(t.at(f + "_error")[1])) << f;
  }
  fs::remove_all("accuracy_stats");
}

// The presets are case files (cases/fast.toml, cases/fine.toml): each is the
// default case with the settings of the study's row of the same meaning
// ("fast", "reference") and nothing else.
TEST(AccuracyStudy, PresetFilesAreTheStudysRows) {
  const std::string dir = std::string(BUBBLEBED_SOURCE_DIR) + "/cases/";
  for (const auto& [file, row] : {std::pair<std::string, std::string>{"fast.toml", "fast"},
                                  {"fine.toml", "reference"}}) {
    const Case preset = read_case_file(dir + file).c;
    preset.validate();
    const Case from_row = row_case(Case{}, find_name(kStudyRows, row)->value);
    EXPECT_EQ(to_toml(preset), to_toml(from_row)) << file;
    EXPECT_NE(to_toml(preset), to_toml(Case{})) << file;
  }
}
