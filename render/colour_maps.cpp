// render/colour_maps.cpp: viridis as a function and as a vtkLookupTable.
#include "render/colour_maps.hpp"

#include <algorithm>
#include <cmath>

#include <vtkLookupTable.h>

namespace bubblebed::render {

namespace {
// Entries 0, 25, 51, 76, 102, 127, 153, 178, 204, 229, 255 of viridis.
constexpr int kSamples = 11;
constexpr double kViridis[kSamples][3] = {
    {0.267004, 0.004874, 0.329415}, {0.282623, 0.140926, 0.457517},
    {0.253935, 0.265254, 0.529983}, {0.206756, 0.371758, 0.553117},
    {0.163625, 0.471133, 0.558148}, {0.127568, 0.566949, 0.550556},
    {0.134692, 0.658636, 0.517649}, {0.266941, 0.748751, 0.440573},
    {0.477504, 0.821444, 0.318195}, {0.741388, 0.873449, 0.149561},
    {0.993248, 0.906157, 0.143936}};
}  // namespace

void viridis(double t, double rgb[3]) {
  // (NaN, which std::clamp passes through, is drawn as 0)
  const double s = (std::isnan(t) ? 0.0 : std::clamp(t, 0.0, 1.0)) * (kSamples - 1);
  const int k = std::min(static_cast<int>(s), kSamples - 2);
  const double w = s - k;
  for (int c = 0; c < 3; ++c) rgb[c] = (1.0 - w) * kViridis[k][c] + w * kViridis[k + 1][c];
}

vtkSmartPointer<vtkLookupTable> viridis_table(double lo, double hi) {
  constexpr int kColours = 256;
  auto table = vtkSmartPointer<vtkLookupTable>::New();
  table->SetNumberOfTableValues(kColours);
  table->SetTableRange(lo, hi);
  for (int i = 0; i < kColours; ++i) {
    double rgb[3];
    viridis(i / (kColours - 1.0), rgb);
    table->SetTableValue(i, rgb[0], rgb[1], rgb[2], 1.0);
  }
  table->SetUseBelowRangeColor(false);
  table->SetUseAboveRangeColor(false);
  table->Build();
  return table;
}

}  // namespace bubblebed::render
