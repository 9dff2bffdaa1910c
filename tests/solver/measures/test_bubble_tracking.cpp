// The bubble census and tracking on synthetic porosity fields with known
// bubbles (measures/bubble_regions.hpp, bubble_tracker.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "solver/measures/bubble_regions.hpp"
#include "solver/measures/bubble_tracker.hpp"

using namespace bubblebed;

namespace {

// The paper's grid: 20 x 108 cells of 4.5 x 4.63 mm.
Grid paper_grid() { return Grid(20, 108, 0.09, 0.5); }

// Emulsion (eps 0.45) below row `surface`, freeboard (eps 1) above it.
CellField bed(const Grid& g, int surface = 40) {
  CellField eps(g, 0.45);
  for (int j = surface; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) eps(i, j) = 1.0;
  return eps;
}

// A bubble (eps 0.95): the cells whose centres lie within r of (x, y).
void add_disc(const Grid& g, CellField& eps, double x, double y, double r) {
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i)
      if (std::hypot(g.x_centre(i) - x, g.y_centre(j) - y) <= r) eps(i, j) = 0.95;
}

int cells_within(const Grid& g, double x, double y, double r) {
  int n = 0;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) n += std::hypot(g.x_centre(i) - x, g.y_centre(j) - y) <= r;
  return n;
}

std::vector<TrackedBubble> track(BubbleTracker& t, const Grid& g, const CellField& eps) {
  BubbleCensus census;
  find_bubble_regions(g, eps, 0.8, census);
  std::vector<TrackedBubble> out;
  t.update(census, out);
  return out;
}

}  // namespace

TEST(BubbleRegions, TwoDiscsAndTheFreeboard) {
  const Grid g = paper_grid();
  CellField eps = bed(g);
  const double r = 3.2 * g.dx;
  add_disc(g, eps, g.x_centre(5), g.y_centre(10), r);
  add_disc(g, eps, g.x_centre(14), g.y_centre(25), r);
  BubbleCensus c;
  find_bubble_regions(g, eps, 0.8, c);
  ASSERT_EQ(c.regions.size(), 3u);
  int freeboards = 0;
  for (const BubbleRegion& b : c.regions) freeboards += b.freeboard;
  EXPECT_EQ(freeboards, 1);
  const BubbleRegion& low = c.regions[0];  // labelled first: lowest cell first
  EXPECT_FALSE(low.freeboard);
  EXPECT_EQ(low.cells, cells_within(g, g.x_centre(5), g.y_centre(10), r));
  EXPECT_NEAR(low.area_m2, low.cells * g.dx * g.dy, 1e-15);
  // a digitized disc centred on a cell centre is symmetric: its centroid is the centre
  EXPECT_NEAR(low.x_m, g.x_centre(5), 1e-12);
  EXPECT_NEAR(low.y_m, g.y_centre(10), 1e-12);
  // its disc-equivalent diameter is the disc's within the digitization (a few %)
  EXPECT_NEAR(equivalent_diameter(low.area_m2), 2.0 * r, 0.06 * 2.0 * r);
  // the top row of the freeboard region reaches the domain's top
  EXPECT_NEAR(c.regions[2].top_m, g.height, 1e-12);
}

TEST(BubbleRegions, CellsTouchingAtACornerAreTwoBubblesAndTheThresholdIsStrict) {
  const Grid g = paper_grid();
  CellField eps = bed(g);
  eps(3, 5) = 0.95;
  eps(4, 6) = 0.95;   // diagonal neighbour: not joined (4-connectivity)
  eps(10, 5) = 0.8;   // at the threshold: not bubble (eps_g above it is)
  BubbleCensus c;
  find_bubble_regions(g, eps, 0.8, c);
  ASSERT_EQ(c.regions.size(), 3u);  // two single cells and the freeboard
  EXPECT_EQ(c.regions[0].cells, 1);
  EXPECT_EQ(c.regions[1].cells, 1);
  EXPECT_EQ(c.labels[10 + g.nx * 5], -1);
}

TEST(BubbleTracker, ARisingBubbleKeepsItsIdAndErupts) {
  const Grid g = paper_grid();
  BubbleTracker t;
  long id = -1;
  const double r = 2.5 * g.dx;
  // one cell row per census, from row 8 until it joins the freeboard at row 40
  for (int j = 8;; ++j) {
    CellField eps = bed(g);
    add_disc(g, eps, g.x_centre(10), g.y_centre(j), r);
    const auto out = track(t, g, eps);
    if (j + 3 >= 40) {  // touches the freeboard: no bubble left, the old one erupted
      ASSERT_EQ(out.size(), 1u);
      EXPECT_EQ(out[0].event, BubbleEvent::erupted);
      EXPECT_EQ(out[0].id, id);
      break;
    }
    ASSERT_EQ(out.size(), 1u) << "row " << j;
    EXPECT_EQ(out[0].event, BubbleEvent::present);
    if (id < 0) id = out[0].id;
    EXPECT_EQ(out[0].id, id);
    EXPECT_NEAR(out[0].region.y_m, g.y_centre(j), 1e-12);
  }
}

TEST(BubbleTracker, MergeSplitAndVanish) {
  const Grid g = paper_grid();
  BubbleTracker t;
  CellField a = bed(g);
  add_disc(g, a, g.x_centre(5), g.y_centre(15), 2.2 * g.dx);   // larger
  add_disc(g, a, g.x_centre(13), g.y_centre(15), 1.2 * g.dx);  // smaller
  const auto first = track(t, g, a);
  ASSERT_EQ(first.size(), 2u);
  const long big = first[0].id, small = first[1].id;
  // both grow into one region: the one that shares more cells keeps its id
  CellField merged = bed(g);
  for (int i = 2; i <= 14; ++i)
    for (int j = 13; j <= 17; ++j) merged(i, j) = 0.95;
  const auto second = track(t, g, merged);
  ASSERT_EQ(second.size(), 2u);
  EXPECT_EQ(second[0].id, small);
  EXPECT_EQ(second[0].event, BubbleEvent::merged);
  EXPECT_EQ(second[1].id, big);
  EXPECT_EQ(second[1].event, BubbleEvent::present);
  // it splits: the larger part keeps the id, the other is new
  CellField split = bed(g);
  for (int j = 13; j <= 17; ++j) {
    for (int i = 2; i <= 9; ++i) split(i, j) = 0.95;
    for (int i = 12; i <= 14; ++i) split(i, j) = 0.95;
  }
  const auto third = track(t, g, split);
  ASSERT_EQ(third.size(), 2u);
  EXPECT_EQ(third[0].id, big);
  EXPECT_GT(third[1].id, std::max(big, small));
  // refilled by particles: both vanish
  const auto fourth = track(t, g, bed(g));
  ASSERT_EQ(fourth.size(), 2u);
  EXPECT_EQ(fourth[0].event, BubbleEvent::vanished);
  EXPECT_EQ(fourth[1].event, BubbleEvent::vanished);
}
