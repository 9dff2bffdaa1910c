// The pieces the accuracy study's two parts share (app/accuracy_study.cpp,
// app/accuracy_statistics.cpp): number lists from the command line, table
// cells, text files, and the Pareto plot (error against wall time, one
// series per group of knobs).
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "app/accuracy_ladder.hpp"

namespace bubblebed {

// "a,b,c" -> numbers > 0; throws std::invalid_argument naming `option`.
std::vector<double> parse_numbers(const std::string& option, const std::string& list);

// A table cell: "-" for NaN (Markdown); csv_number(): "nan".
std::string format(const char* fmt, double x);
std::string csv_number(const char* fmt, double x);

// Writes the file; throws std::runtime_error naming it.
void write_text(const std::filesystem::path& file, const std::string& text);

// Points (row, (wall time per simulated second, error)); rows of knobs the
// plot does not group (the chaos floor) and points that are not finite
// and positive are left out. log_y: a log error axis; otherwise from 0
// with the ratio-1 line (the reference's seed scatter).
using ParetoPoints = std::vector<std::pair<const Named<StudyRow>*, std::pair<double, double>>>;
void plot_pareto(const std::filesystem::path& file, const std::string& title,
                 const std::string& y_label, const ParetoPoints& points, bool log_y);

}  // namespace bubblebed
