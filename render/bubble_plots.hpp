// render/bubble_plots.hpp: the bubble statistics of `bubblebed analyze`
// (analysis/bubble_statistics.hpp) as PNG charts next to the analysis:
//   bubble_sizes.png  mean equivalent diameter against height, Darton et al. (1977)
//   bubble_rise.png   each fitted track's rise velocity against its diameter,
//                     k sqrt(g D_b) for k = 0.5 (2D) and 0.711 (3D), and the
//                     2D one plus the excess gas U - U_mf
#pragma once

#include <string>
#include <vector>

#include "analysis/bubble_statistics.hpp"

namespace bubblebed::render {

// Writes the plots that have data into dir; returns their paths.
std::vector<std::string> write_bubble_plots(const std::string& dir, const BubbleStatistics& b);

}  // namespace bubblebed::render
