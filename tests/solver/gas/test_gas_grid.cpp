// The staggered grid (grid.hpp): geometry, extents of the three field
// types, index maps, and that the types do not mix.
#include <gtest/gtest.h>

#include <type_traits>

#include "solver/gas/grid.hpp"

using namespace bubblebed;

// Mixing the staggered types must not compile.
static_assert(!std::is_convertible<XFaceField, CellField>::value,
              "x-face field is not a cell field");
static_assert(!std::is_convertible<YFaceField, XFaceField>::value,
              "y-face field is not an x-face field");
static_assert(!std::is_assignable<CellField&, YFaceField>::value, "no assignment across locations");
static_assert(!std::is_constructible<XFaceField, YFaceField>::value,
              "no conversion across locations");

TEST(GasGrid, GeometryAndExtents) {
  const Grid g(20, 108, 0.09, 0.5);
  EXPECT_DOUBLE_EQ(g.dx, 0.0045);
  EXPECT_DOUBLE_EQ(g.dy, 0.5 / 108);
  EXPECT_DOUBLE_EQ(g.x_centre(0), 0.00225);
  EXPECT_DOUBLE_EQ(g.x_face(20), 0.09);
  EXPECT_DOUBLE_EQ(g.y_face(108), 0.5);
  const CellField p(g);
  const XFaceField u(g);
  const YFaceField v(g);
  EXPECT_EQ(p.size(), 20u * 108u);
  EXPECT_EQ(u.size(), 21u * 108u);
  EXPECT_EQ(v.size(), 20u * 109u);
  EXPECT_EQ(u.index(3, 2), 3 + 21 * 2);
  EXPECT_EQ(v.index(3, 2), 3 + 20 * 2);
  EXPECT_TRUE(u.matches(g));
  EXPECT_FALSE(u.matches(Grid(21, 108, 0.09, 0.5)));
  EXPECT_THROW(Grid(1, 5, 1.0, 1.0), std::invalid_argument);
}
