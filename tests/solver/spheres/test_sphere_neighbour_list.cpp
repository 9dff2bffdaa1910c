// The spheres' neighbour list against a brute-force O(N^2) search: the same
// pairs within d + skin on random configurations of the slab, spheres at
// the plates and in the corners included; and the history carried over a
// rebuild.
#include <gtest/gtest.h>

#include <set>
#include <utility>
#include <vector>

#include "solver/spheres/sphere_neighbour_list.hpp"
#include "solver/util/random.hpp"

using namespace bubblebed;

namespace {

using PairSet = std::set<std::pair<int, int>>;

struct Cloud {
  std::vector<double> x, y, z;
};

Cloud random_points(const SlabGeometry& b, int n, std::uint64_t seed) {
  Random rng(seed);
  Cloud c;
  for (int i = 0; i < n; ++i) {
    c.x.push_back(rng.uniform(0.0, b.width));
    c.y.push_back(rng.uniform(0.0, b.height));
    c.z.push_back(rng.uniform(0.0, b.depth));
  }
  return c;
}

PairSet brute_force(const Cloud& c, double cutoff) {
  PairSet s;
  for (std::size_t i = 0; i < c.x.size(); ++i)
    for (std::size_t j = i + 1; j < c.x.size(); ++j) {
      const double dx = c.x[j] - c.x[i], dy = c.y[j] - c.y[i], dz = c.z[j] - c.z[i];
      if (dx * dx + dy * dy + dz * dz < cutoff * cutoff) s.insert({int(i), int(j)});
    }
  return s;
}

PairSet listed(const SphereNeighbourList& nl) {
  PairSet s;
  for (std::size_t k = 0; k < nl.pair_count(); ++k) s.insert({nl.firsts()[k], nl.partners()[k]});
  return s;
}

}  // namespace

TEST(SphereNeighbourList, SameAsBruteForceOnRandomConfigurations) {
  const SlabGeometry box{0.02, 0.03, 0.008};
  const double d = 1.545e-3, skin = 0.25 * d;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Cloud c = random_points(box, 1500, seed);
    SphereNeighbourList nl(box, d, skin);
    nl.build(c.x.data(), c.y.data(), c.z.data(), c.x.size());
    const PairSet expected = brute_force(c, d + skin);
    EXPECT_EQ(listed(nl), expected) << "seed " << seed;
    EXPECT_GT(expected.size(), 1000u);
    // the reverse index lists each pair once, under its second sphere
    std::size_t reverse = 0;
    for (std::size_t j = 0; j < c.x.size(); ++j)
      for (int m = nl.rev_start_array()[j]; m < nl.rev_start_array()[j + 1]; ++m, ++reverse)
        EXPECT_EQ(nl.partners()[nl.rev_pairs()[m]], static_cast<int>(j));
    EXPECT_EQ(reverse, nl.pair_count());
  }
}

TEST(SphereNeighbourList, HistoryCarriesOverRebuildsAndNewPairsStartAtZero) {
  const SlabGeometry box{0.01, 0.01, 0.008};
  const double d = 1.545e-3, skin = 0.25 * d;
  Cloud c{{0.002, 0.0031, 0.008}, {0.005, 0.005, 0.005}, {0.004, 0.004, 0.004}};
  SphereNeighbourList nl(box, d, skin);
  nl.build(c.x.data(), c.y.data(), c.z.data(), 3);
  ASSERT_EQ(nl.pair_count(), 1u);
  const double xi[3] = {1e-6, -2e-6, 3e-6};
  ASSERT_TRUE(nl.set_history(1, 0, xi));
  c.x[2] = 0.0042;  // the third sphere comes close to the second
  nl.build(c.x.data(), c.y.data(), c.z.data(), 3);
  ASSERT_EQ(nl.pair_count(), 2u);
  for (int k = 0; k < 2; ++k) {
    const bool old_pair = nl.firsts()[k] == 0 && nl.partners()[k] == 1;
    for (int comp = 0; comp < 3; ++comp)
      EXPECT_EQ(nl.history(comp)[k], old_pair ? xi[comp] : 0.0) << "pair " << k;
  }
}
