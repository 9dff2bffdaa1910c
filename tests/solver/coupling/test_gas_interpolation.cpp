// Gas velocity and pressure gradient at particle centres: bilinear on the
// staggered grid, exact for linear fields (gas_interpolation.hpp).
#include <gtest/gtest.h>

#include <random>

#include "solver/coupling/gas_interpolation.hpp"

using namespace bubblebed;

TEST(GasInterpolation, ExactForLinearFields) {
  const Grid g(20, 108, 0.09, 0.5);
  XFaceField u(g);
  YFaceField v(g);
  CellField p(g);
  const auto fu = [](double x, double y) { return 0.3 + 2.0 * x - 1.5 * y; };
  const auto fv = [](double x, double y) { return -0.7 + 0.5 * x + 3.0 * y; };
  const auto fp = [](double x, double y) { return 100.0 - 40.0 * x - 600.0 * y; };
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i <= g.nx; ++i) u(i, j) = fu(g.x_face(i), g.y_centre(j));
  for (int j = 0; j <= g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) v(i, j) = fv(g.x_centre(i), g.y_face(j));
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) p(i, j) = fp(g.x_centre(i), g.y_centre(j));
  std::mt19937_64 rng(5);
  // inside the outermost nodes of every field: [dx, W - dx] x [dy, H - dy]
  std::uniform_real_distribution<double> ux(g.dx, g.width - g.dx), uy(g.dy, g.height - g.dy);
  const std::size_t n = 500;
  std::vector<double> x(n), y(n), ug(n), vg(n), gx(n), gy(n);
  for (std::size_t k = 0; k < n; ++k) {
    x[k] = ux(rng);
    y[k] = uy(rng);
  }
  interpolate_gas(g, u, v, p, x.data(), y.data(), n, {ug.data(), vg.data(), gx.data(), gy.data()});
  for (std::size_t k = 0; k < n; ++k) {
    EXPECT_NEAR(ug[k], fu(x[k], y[k]), 1e-12);
    EXPECT_NEAR(vg[k], fv(x[k], y[k]), 1e-12);
    EXPECT_NEAR(gx[k], -40.0, 1e-9);
    EXPECT_NEAR(gy[k], -600.0, 1e-9);
    EXPECT_NEAR(interpolate_cells(g, p, x[k], y[k]), fp(x[k], y[k]), 1e-9);
  }
}
