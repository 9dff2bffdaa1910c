// The bubble statistics (bubble_statistics.hpp) in the analysis report: a
// section of analysis.md, rows of analysis_steady.csv, and two tables,
// analysis_bubble_sizes.csv (diameter by height, Darton et al.) and
// analysis_bubble_rises.csv (one fitted track per row).
#pragma once

#include <functional>
#include <ostream>
#include <string>

#include "analysis/bubble_statistics.hpp"

namespace bubblebed {

void write_bubble_markdown(const BubbleStatistics& b, std::ostream& out);

// Calls row(signal, figure, stats, unit) for each figure, as the steady rows.
using SteadyRow = std::function<void(const std::string&, const std::string&, const FigureStats&,
                                     const std::string&)>;
void write_bubble_steady_rows(const BubbleStatistics& b, const SteadyRow& row);

void write_bubble_sizes_csv(const BubbleStatistics& b, std::ostream& out);
void write_bubble_rises_csv(const BubbleStatistics& b, std::ostream& out);

}  // namespace bubblebed
