// The state of the live page (render/live_state.hpp): RUN_DIR/live_state.js
// names the newest frame, holds the traces of diagnostics.csv up to the
// frame's time in the unit shown, a long trace thinned to at most
// kMostPoints points that keep the smallest and the largest value of every
// span, and says how the run ended.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "render/live_state.hpp"
#include "tests/render/render_test_support.hpp"

using namespace bubblebed;
using namespace bubblebed::render;

namespace {

std::string text_of(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The numbers of the k-th "points": [...] of the state ("null" as NaN).
std::vector<double> points(const std::string& js, int k) {
  std::size_t at = 0;
  for (int n = 0; n <= k; ++n) at = js.find("\"points\": [", at) + 11;
  const std::string list = js.substr(at, js.find(']', at) - at);
  std::vector<double> values;
  std::stringstream s(list);
  std::string field;
  while (std::getline(s, field, ','))
    values.push_back(field == "null" ? std::nan("") : std::strtod(field.c_str(), nullptr));
  return values;
}

LiveSetup setup(const std::filesystem::path& dir) {
  LiveSetup s;
  s.run_dir = dir.string();
  s.title = "a \"quoted\" run";
  s.diagnostics = (dir / "diagnostics.csv").string();
  s.time_column = "t_s";
  s.end_time = 10.0;
  s.traces = {{"bed_height_p99_m", "Bed height", "cm", 100.0},
              {"pressure_45mm_Pa", "Pressure at 45 mm", "Pa", 1.0}};
  return s;
}

}  // namespace

TEST(LiveState, TheTracesEndAtTheFramesTimeInTheUnitShown) {
  const auto dir = test::fresh_dir("live_state_frame");
  std::ofstream(dir / "diagnostics.csv")
      << "t_s,bed_height_p99_m,pressure_45mm_Pa\n0,0.1,700\n0.001,0.11,nan\n0.002,0.12,650\n";
  LiveState live(setup(dir));
  std::string js = text_of(dir / kLiveStateFile);
  EXPECT_NE(js.find("\"frames\": []"), std::string::npos) << js;
  EXPECT_NE(js.find("\"time\": null"), std::string::npos) << js;
  EXPECT_NE(js.find("\"run\": \"a \\\"quoted\\\" run\""), std::string::npos) << js;
  EXPECT_EQ(points(js, 0), (std::vector<double>{0, 10}));  // the row at t = 0 only

  live.frame_written({"frames/combined_000001.png"}, 0.001);
  js = text_of(dir / kLiveStateFile);
  EXPECT_NE(js.find("\"frames\": [\"frames/combined_000001.png\"]"), std::string::npos) << js;
  EXPECT_NE(js.find("\"state\": \"running\""), std::string::npos) << js;
  EXPECT_EQ(points(js, 0), (std::vector<double>{0, 10, 0.001, 11}));
  const std::vector<double> p = points(js, 1);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[1], 700);
  EXPECT_TRUE(std::isnan(p[3])) << "a value that is not a number is a gap (null)";

  live.ended(LiveEnd::finished, "The run has finished at t = 0.002 s.");
  js = text_of(dir / kLiveStateFile);
  EXPECT_NE(js.find("\"state\": \"finished\", \"message\": \"The run has finished at t = 0.002 s.\""),
            std::string::npos) << js;
  EXPECT_EQ(points(js, 0).size(), 6u) << "at the end, every row";
  EXPECT_FALSE(std::filesystem::exists(dir / (std::string(kLiveStateFile) + ".tmp")));
}

TEST(LiveState, ALongTraceIsThinnedKeepingTheExtremesOfEverySpan) {
  const auto dir = test::fresh_dir("live_state_long");
  const int rows = 20001;  // 20 s at a row per ms
  const int spike = 12345;
  std::ofstream csv(dir / "diagnostics.csv");
  csv << "t_s,bed_height_p99_m,pressure_45mm_Pa\n";
  for (int k = 0; k < rows; ++k)  // a 50 Hz pressure, one row far above the rest
    csv << 1e-3 * k << "," << 0.1 << "," << (k == spike ? 2000.0 : 700.0 + 50.0 * std::sin(0.1 * M_PI * k))
        << "\n";
  csv.close();
  LiveState live(setup(dir));
  live.ended(LiveEnd::stopped, "A guard stopped the run");
  const std::vector<double> p = points(text_of(dir / kLiveStateFile), 1);
  ASSERT_EQ(p.size() % 2, 0u);
  EXPECT_LE(p.size() / 2, kMostPoints);
  EXPECT_GE(p.size() / 2, kMostPoints / 2);
  double low = 1e9, high = -1e9;
  for (std::size_t k = 0; k + 1 < p.size(); k += 2) {
    if (k > 0) {
      EXPECT_GT(p[k], p[k - 2]) << "in the order of time";
    }
    low = std::min(low, p[k + 1]);
    high = std::max(high, p[k + 1]);
  }
  EXPECT_EQ(high, 2000.0) << "the one row far above the rest is kept";
  EXPECT_NEAR(low, 650.0, 0.5) << "the troughs of the fast signal are kept";
  EXPECT_NEAR(p[p.size() - 2], 20.0, 0.5) << "up to the last row";
}
