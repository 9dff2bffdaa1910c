#include "solver/measures/bubble_regions.hpp"

#include <algorithm>
#include <cmath>


namespace bubblebed {

double equivalent_diameter(double area_m2) { return std::sqrt(4.0 * area_m2 / M_PI); }

namespace {

// Flood fill of one region from cell `seed` (labelled `label` already).
void fill_region(const Grid& g, int seed, int label, BubbleCensus& c) {
  BubbleRegion r;
  r.bottom_m = g.height;
  c.stack.clear();
  c.stack.push_back(seed);
  while (!c.stack.empty()) {
    const int k = c.stack.back();
    c.stack.pop_back();
    const int i = k % g.nx, j = k / g.nx;
    ++r.cells;
    r.x_m += g.x_centre(i);
    r.y_m += g.y_centre(j);
    r.bottom_m = std::min(r.bottom_m, g.y_face(j));
    r.top_m = std::max(r.top_m, g.y_face(j + 1));
    r.freeboard = r.freeboard || j == g.ny - 1;
    const auto visit = [&](int ni, int nj) {
      if (ni < 0 || ni >= g.nx || nj < 0 || nj >= g.ny) return;
      const int n = ni + g.nx * nj;
      if (c.labels[n] != -2) return;
      c.labels[n] = label;
      c.stack.push_back(n);
    };
    visit(i - 1, j);
    visit(i + 1, j);
    visit(i, j - 1);
    visit(i, j + 1);
  }
  r.x_m /= r.cells;
  r.y_m /= r.cells;
  r.area_m2 = r.cells * g.cell_volume();
  c.regions.push_back(r);
}

}  // namespace

void find_bubble_regions(const Grid& g, const CellField& porosity, double threshold,
                         BubbleCensus& c) {
  const int n = g.cell_count();
  c.labels.resize(static_cast<std::size_t>(n));
  c.regions.clear();
  // -2: a bubble cell not yet reached, -1: not bubble
  for (int k = 0; k < n; ++k) c.labels[k] = porosity[k] > threshold ? -2 : -1;
  for (int k = 0; k < n; ++k) {
    if (c.labels[k] != -2) continue;
    const int label = static_cast<int>(c.regions.size());
    c.labels[k] = label;
    fill_region(g, k, label, c);
  }
}

}  // namespace bubblebed
