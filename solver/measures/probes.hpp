// What is measured on the gas grid (MODEL.md section 6):
//  - the solids fraction 1 - eps_g and the pressure averaged over the
//    horizontal line y = h across the whole width (cell values interpolated
//    linearly between the row centres at each column, then averaged);
//  - the bed-surface height from the solids profile: the highest y at which
//    the row-averaged disc-area fraction (1 - eps_2D) crosses
//    kProfileSurfaceFraction, interpolated between row centres.
#pragma once

#include "solver/gas/grid.hpp"

namespace bubblebed {

struct LineAverage {
  double solids_fraction;  // -, 1 - eps_g (3D, floored: the eps of the gas equations)
  double pressure;         // Pa
};

LineAverage line_average(const Grid& g, const CellField& porosity, const CellField& pressure,
                         double height);

// The surface of the bed in the solids-fraction profile [choice].
constexpr double kProfileSurfaceFraction = 0.25;  // - (area fraction)
double bed_height_profile(const Grid& g, const CellField& area_porosity,
                          double surface_fraction = kProfileSurfaceFraction);

// Cells with eps_g above the threshold, m^2 of bed area (a bubble measure).
double bubble_area(const Grid& g, const CellField& porosity, double threshold, double below_height);

}  // namespace bubblebed
