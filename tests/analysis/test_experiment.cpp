// The experiment (analysis/experiment.hpp): the embedded files equal the
// shared reference files and parse with their row counts, and give the
// digitized extremes in the paper's windows.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "analysis/experiment.hpp"
#include "analysis/signal_analysis.hpp"

using namespace bubblebed;

namespace {

const std::string kReferenceDir =
    std::string(BUBBLEBED_SOURCE_DIR) + "/cases/reference/vanwachem2001/";

std::string read_text(const std::string& file) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST(Experiment, ReferenceCsvsAreEmbeddedVerbatimAndParse) {
  for (const char* name : {"height.csv", "relative_pressure.csv", "solids_fraction.csv"}) {
    ASSERT_NE(embedded_reference_csv(name), nullptr) << name;
    EXPECT_EQ(std::string(embedded_reference_csv(name)), read_text(kReferenceDir + name)) << name;
  }
  const ExperimentSeries e = embedded_experiment();
  EXPECT_EQ(e.bed_height.t_s.size(), 45u);
  EXPECT_EQ(e.relative_pressure.t_s.size(), 87u);
  EXPECT_EQ(e.solids_fraction.t_s.size(), 105u);
}

TEST(Experiment, ExperimentFiguresInThePaperWindows) {
  const ExperimentSeries e = embedded_experiment();
  const SignalAnalysis solids = analyze_signal(e.solids_fraction, 2.0, 4.0, 1e-3, false);
  const SignalAnalysis pressure = analyze_signal(e.relative_pressure, 3.0, 6.0, 1e-3, false);
  const SignalAnalysis height = analyze_signal(e.bed_height, 2.0, 4.0, 1e-3, false);
  const std::pair<const char*, const SignalAnalysis*> all[] = {
      {"solids fraction", &solids}, {"relative pressure [Pa]", &pressure},
      {"bed height [m]", &height}};
  for (const auto& [name, a] : all)
    std::printf("experiment %-22s %.3f-%.3f s: min %.5g max %.5g range %.5g mean %.5g, "
                "dominant %.3f Hz (bin %.3f), cycles %.2f (%d crossings)\n",
                name, a->stats.start_s, a->stats.end_s, a->stats.min, a->stats.max,
                a->stats.range, a->stats.mean, a->dominant.frequency_hz,
                a->dominant.resolution_hz, a->cycles.cycles, a->cycles.crossings);
  // The digitized extremes, read off the files by eye.
  EXPECT_DOUBLE_EQ(solids.stats.min, 0.13458);
  EXPECT_DOUBLE_EQ(solids.stats.max, 0.50884);
  EXPECT_DOUBLE_EQ(pressure.stats.min, -180.08);
  EXPECT_DOUBLE_EQ(pressure.stats.max, 180.66);
  EXPECT_DOUBLE_EQ(height.stats.min, 0.09366);
  EXPECT_DOUBLE_EQ(height.stats.max, 0.1492);
  // The paper: "maximum just over 0.5, minimum about 0.15".
  EXPECT_GT(solids.stats.min, 0.13);
  EXPECT_LT(solids.stats.min, 0.15);
  EXPECT_NEAR(solids.stats.max, 0.5, 0.02);
  for (const auto& [name, a] : all) {
    EXPECT_EQ(a->coverage, Coverage::complete) << name;
    // The paper counts 5.5-7 cycles: 2-3.5 Hz; 4-8 cycles is a sanity band.
    EXPECT_GT(a->cycles.cycles, 4.0) << name;
    EXPECT_LT(a->cycles.cycles, 8.0) << name;
    EXPECT_GT(a->dominant.frequency_hz, 1.5) << name;
    EXPECT_LT(a->dominant.frequency_hz, 4.0) << name;
  }
}
