// The paper's figures of one signal over every window of a long run: the
// windows [start, start + L), [start + L, start + 2 L), ... that the data
// cover completely (L = 2 s for the solids fraction and the bed height,
// 3 s for the pressure, as the paper's), each analysed as the paper's one
// window is (signal_analysis.hpp), and each figure's mean, standard
// deviation (n - 1) and range over the windows. A single window of a
// chaotic bed moves by +-2 Hz between runs that differ by round-off: the
// spread over windows says how far a figure can be trusted.
#pragma once

#include <string>

#include "analysis/signal_analysis.hpp"

namespace bubblebed {

struct FigureStats {
  double mean = 0.0, std = 0.0, min = 0.0, max = 0.0;
  int n = 0;
};

struct WindowStatistics {
  double start_s = 0.0, length_s = 0.0;   // the first window's start, the windows' length
  int windows = 0;
  FigureStats min, max, range, mean, frequency, cycles;
};

// The statistics of the values.
FigureStats figure_stats(const std::vector<double>& values);
// "mean +- std [min, max]" with `decimals`, "-" for none.
std::string spread(const FigureStats& f, int decimals);

WindowStatistics window_statistics(const Series& s, double start_s, double length_s,
                                   double step_s, bool subtract_mean);

}  // namespace bubblebed
