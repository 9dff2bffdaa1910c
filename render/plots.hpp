// render/plots.hpp: line charts as PNG files (vtkChartXY, offscreen).
//
// Time series (bed height, solids fraction or pressure against time, the
// simulation and the experiment overlaid) and spectra (power against
// frequency, log power axis). Axis titles carry the units, e.g.
// "time [s]"; every series has a name in the legend and a style. Colours
// are the Okabe-Ito palette (distinguishable with colour-blindness), in the
// order of the series.
#pragma once

#include <string>
#include <vector>

namespace bubblebed::render {

enum class LineStyle { solid, dashed, dotted, markers };

struct Series {
  std::string name;
  std::vector<double> x, y;
  LineStyle style = LineStyle::solid;
};

// Throws std::invalid_argument for no series or x, y of different sizes.
void plot_lines(const std::string& path, const std::string& title, const std::string& x_label,
                const std::string& y_label, const std::vector<Series>& series,
                int width = 1000, int height = 600, bool log_y = false);

// Points (each series' own style) with the axes padded around them: cost
// against error (the Pareto plots of `study accuracy`). A log y axis puts
// the legend in the lower left corner, which such a plot leaves empty; a
// linear one starts at 0 (errors) and keeps the legend in the upper right.
void plot_scatter(const std::string& path, const std::string& title, const std::string& x_label,
                  const std::string& y_label, const std::vector<Series>& series, bool log_y,
                  int width = 1000, int height = 600);

// plot_lines with x = frequency [Hz] and a logarithmic y axis (power > 0).
void plot_spectrum(const std::string& path, const std::string& title,
                   const std::string& power_label, const std::vector<Series>& series,
                   int width = 1000, int height = 600);

}  // namespace bubblebed::render
