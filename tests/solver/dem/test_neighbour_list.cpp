// The Verlet neighbour list against a brute-force O(N^2) search: the set of
// pairs within d + skin, and hence the contact set, must be exactly the same
// on random configurations, with particles at walls and in corners.
#include <gtest/gtest.h>

#include <set>
#include <utility>
#include <vector>

#include "solver/dem/neighbour_list.hpp"
#include "solver/util/random.hpp"

using namespace bubblebed;

namespace {

using PairSet = std::set<std::pair<int, int>>;

PairSet brute_force(const std::vector<double>& x, const std::vector<double>& y, double cutoff) {
  PairSet s;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j) {
      const double dx = x[j] - x[i], dy = y[j] - y[i];
      if (dx * dx + dy * dy < cutoff * cutoff) s.insert({int(i), int(j)});
    }
  return s;
}

PairSet listed(const NeighbourList& nl, std::size_t n) {
  PairSet s;
  for (std::size_t i = 0; i < n; ++i)
    for (int k = nl.start(i); k < nl.start(i + 1); ++k) s.insert({int(i), nl.partner(k)});
  return s;
}

}  // namespace

TEST(NeighbourList, SameAsBruteForceOnRandomConfigurations) {
  const double W = 0.02, H = 0.03, d = 1.545e-3, skin = 0.25 * d;
  Random rng(42);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 150 + 20 * trial;  // from sparse to dense enough for overlaps
    std::vector<double> x(n), y(n);
    for (int i = 0; i < n; ++i) {
      x[i] = rng.uniform(0.0, W);
      y[i] = rng.uniform(0.0, H);
    }
    // Particles exactly at walls and in the four corners, and slightly outside.
    x[0] = 0.0; y[0] = 0.0;
    x[1] = W; y[1] = H;
    x[2] = 0.0; y[2] = H;
    x[3] = W; y[3] = 0.0;
    x[4] = 0.5 * d; y[4] = 0.5 * H;
    x[5] = W - 0.5 * d; y[5] = 0.3 * d;
    x[6] = -0.1 * d; y[6] = 0.5 * d;  // outside: binned into the edge cell
    NeighbourList nl(W, H, d, skin);
    nl.build(x.data(), y.data(), n);
    EXPECT_EQ(listed(nl, n), brute_force(x, y, d + skin)) << "trial " << trial;
    // The reverse index lists every pair exactly once, sorted by first index.
    std::size_t reverse_total = 0;
    for (int j = 0; j < n; ++j)
      for (int m = nl.rev_start(j); m < nl.rev_start(j + 1); ++m) {
        const int k = nl.rev_pairs()[m];
        EXPECT_EQ(nl.partner(k), j);
        if (m > nl.rev_start(j)) {
          EXPECT_LT(nl.first_of(nl.rev_pairs()[m - 1]), nl.first_of(k));
        }
        ++reverse_total;
      }
    EXPECT_EQ(reverse_total, nl.pair_count());
  }
}

TEST(NeighbourList, HistoryCarriesOverRebuildsAndNewPairsStartAtZero) {
  const double d = 1e-3;
  std::vector<double> x = {0.005, 0.0059, 0.02}, y = {0.005, 0.005, 0.02};
  NeighbourList nl(0.03, 0.03, d, 0.2 * d);
  nl.build(x.data(), y.data(), 3);
  ASSERT_EQ(nl.pair_count(), 1u);
  nl.history()[0] = 1.5e-7;
  // Particle 2 comes close to 1: a new pair (1, 2) appears, (0, 1) keeps its history.
  x[2] = 0.0068;
  y[2] = 0.005;
  nl.build(x.data(), y.data(), 3);
  ASSERT_EQ(nl.pair_count(), 2u);
  EXPECT_EQ(nl.first_of(0), 0);
  EXPECT_EQ(nl.history()[0], 1.5e-7);
  EXPECT_EQ(nl.history()[1], 0.0);
}
