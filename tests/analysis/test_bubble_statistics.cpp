// The bubble statistics (analysis/bubble_statistics.hpp) of a synthetic bed
// with known bubbles: a disc released at the distributor every 0.25 s,
// rising one cell row per 0.01 s census until it erupts at the surface,
// censused and tracked as a run does (measures/bubble_regions.hpp,
// bubble_tracker.hpp); and the correlations (bubble_correlations.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "analysis/bubble_correlations.hpp"
#include "analysis/bubble_statistics.hpp"
#include "analysis/csv_table.hpp"
#include "solver/measures/bubble_regions.hpp"
#include "solver/measures/bubble_tracker.hpp"
#include "solver/run/bubble_recorder.hpp"

using namespace bubblebed;

namespace {

constexpr int kSurface = 40, kFirstRow = 8, kEvery = 25;  // rows, censuses
constexpr double kCensus = 0.01;                           // s

// The rows of bubbles.csv for t = 0 .. end_s.
std::vector<BubbleRow> synthetic_rows(const Grid& g, double end_s) {
  BubbleTracker tracker;
  BubbleCensus census;
  std::vector<TrackedBubble> out;
  std::vector<BubbleRow> rows;
  const int n = static_cast<int>(std::lround(end_s / kCensus));
  for (int k = 0; k <= n; ++k) {
    CellField eps(g, 0.45);
    for (int j = kSurface; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) eps(i, j) = 1.0;
    for (int launch = k - k % kEvery; launch >= 0 && launch > k - 40; launch -= kEvery) {
      const int row = kFirstRow + (k - launch);
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i)
          if (std::hypot(g.x_centre(i) - g.x_centre(10), g.y_centre(j) - g.y_centre(row)) <=
              2.5 * g.dx)
            eps(i, j) = std::max(eps(i, j), 0.95);
    }
    find_bubble_regions(g, eps, 0.8, census);
    tracker.update(census, out);
    for (const TrackedBubble& b : out) {
      const BubbleRegion& r = b.region;
      rows.push_back({k * kCensus, b.id, name_of(kBubbleEvents, b.event), r.cells, r.x_m, r.y_m,
                      r.area_m2, equivalent_diameter(r.area_m2), r.bottom_m, r.top_m});
    }
  }
  return rows;
}

BubbleConditions conditions(double end_s) {
  BubbleConditions c;
  c.inlet_velocity = 0.9;
  c.minimum_fluidization = 0.51;
  c.census_interval_s = kCensus;
  c.start_s = 2.0;
  c.end_s = end_s;
  return c;
}

}  // namespace

TEST(BubbleStatistics, CountEruptionsAndRiseOfAKnownBubbleTrain) {
  const Grid g(20, 108, 0.09, 0.5);
  const auto rows = synthetic_rows(g, 4.0);
  const BubbleStatistics s = bubble_statistics(rows, conditions(4.0));
  ASSERT_EQ(s.windows, 2);
  // a bubble lives from row 8 until its top row (row + 2) touches the
  // freeboard at row 39: 29 censuses, one launched every 25: 116 sightings
  // in each window of 100 censuses
  EXPECT_NEAR(s.count.mean, 1.16, 1e-12);
  EXPECT_NEAR(s.count.std, 0.0, 1e-12);
  EXPECT_NEAR(s.eruptions_per_s.mean, 4.0, 1e-12);  // one per 0.25 s
  // one row per census: u_b = dy / 0.01 s, the same for every track
  ASSERT_GE(s.rises.size(), 7u);
  const double u = g.dy / kCensus;
  const double d = equivalent_diameter(rows.front().area_m2);
  for (const BubbleRise& r : s.rises) {
    EXPECT_NEAR(r.velocity_m_s, u, 1e-9);
    EXPECT_NEAR(r.diameter_m, d, 1e-12);
  }
  EXPECT_NEAR(s.rise_coefficient.mean, u / std::sqrt(9.81 * d), 1e-9);
  EXPECT_NEAR(s.swarm_coefficient.mean, (u - (0.9 - 0.51)) / std::sqrt(9.81 * d), 1e-9);
  // every sighting has the disc's size; the height bins hold them evenly
  EXPECT_NEAR(s.diameter_m.mean, d, 1e-12);
  EXPECT_NEAR(s.diameter_m.std, 0.0, 1e-12);
  ASSERT_FALSE(s.sizes.empty());
  for (const SizeAtHeight& b : s.sizes)
    EXPECT_NEAR(b.darton_m, darton_diameter(0.39, b.height_m, 9.81), 1e-15);
}

TEST(BubbleStatistics, ReadsTheRecordersFileAndRefusesABadRow) {
  const std::string path = "bubble_statistics_test.csv";
  {
    std::ofstream f(path);
    f << kBubblesHeader << "\n"  // the recorder's header (solver/run/bubble_recorder.hpp)
      << "0.01,3,present,5,0.045,0.05,0.0001,0.0113,0.04,0.06\n"
      << "0.02,3,erupted,5,0.045,0.05,0.0001,0.0113,0.04,0.06\n";
  }
  const auto rows = read_bubble_rows(path);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].event, "erupted");
  EXPECT_EQ(rows[1].id, 3);
  EXPECT_DOUBLE_EQ(rows[1].top_m, 0.06);
  {
    std::ofstream f(path, std::ios::app);
    f << "0.03,3,popped,5,0.045,0.05,0.0001,0.0113,0.04,0.06\n";
  }
  try {
    read_bubble_rows(path);
    FAIL() << "an unknown event was read";
  } catch (const AnalysisError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":4"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

// Darton et al. (1977) by hand: U - U_mf = 0.39 m/s, h = 0.1 m:
// 0.54 x 0.39^0.4 x 0.1^0.8 / 9.81^0.2 = 0.03720 m; none at U <= U_mf.
// Pyle & Harrison's 2D rise of a 2 cm bubble: 0.5 sqrt(9.81 x 0.02) = 0.2215 m/s.
TEST(BubbleCorrelations, DartonAndPyleHarrisonByHand) {
  EXPECT_NEAR(darton_diameter(0.39, 0.1, 9.81), 0.03720, 5e-6);
  EXPECT_TRUE(std::isnan(darton_diameter(0.0, 0.1, 9.81)));
  EXPECT_NEAR(isolated_rise_velocity(kRiseCoefficient2D, 0.02, 9.81), 0.2215, 1e-4);
}
