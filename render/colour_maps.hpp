// render/colour_maps.hpp: perceptually uniform colour maps with fixed ranges.
//
// Viridis (van der Walt and Smith, matplotlib 1.5, CC0), sampled at 11
// points of the published 256-entry table and interpolated linearly in RGB.
// A run's frames use the same [lo, hi] so that colours compare over time;
// values outside are clamped to the end colours.
#pragma once

#include <vtkSmartPointer.h>

class vtkLookupTable;

namespace bubblebed::render {

// RGB in [0, 1] of viridis at t in [0, 1] (clamped; NaN gives the colour of 0).
void viridis(double t, double rgb[3]);

// A 256-colour VTK lookup table of viridis over [lo, hi].
vtkSmartPointer<vtkLookupTable> viridis_table(double lo, double hi);

}  // namespace bubblebed::render
