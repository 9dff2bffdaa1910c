#include "analysis/seed_comparison.hpp"

#include <algorithm>

namespace bubblebed {
namespace {

struct Figure {
  const char* name;
  double (*of)(const RunStatistics&);
};
const Figure kFigures[] = {
    {"solids_mean", [](const RunStatistics& s) { return s.solids_fraction.mean; }},
    {"solids_std", [](const RunStatistics& s) { return s.solids_fraction.std; }},
    {"solids_f_hz", [](const RunStatistics& s) { return s.solids_fraction.frequency_hz; }},
    {"pressure_mean_pa", [](const RunStatistics& s) { return s.pressure.mean; }},
    {"pressure_std_pa", [](const RunStatistics& s) { return s.pressure.std; }},
    {"pressure_f_hz", [](const RunStatistics& s) { return s.pressure.frequency_hz; }},
    {"bed_mean_m", [](const RunStatistics& s) { return s.bed_height.mean; }},
    {"bed_std_m", [](const RunStatistics& s) { return s.bed_height.std; }},
    {"bed_f_hz", [](const RunStatistics& s) { return s.bed_height.frequency_hz; }},
    // the validation's amplitudes, window by window
    {"solids_window_min", [](const RunStatistics& s) { return s.solids_fraction.window_min; }},
    {"pressure_window_range_pa", [](const RunStatistics& s) { return s.pressure.window_range; }},
    {"bed_window_min_m", [](const RunStatistics& s) { return s.bed_height.window_min; }},
    {"bed_window_max_m", [](const RunStatistics& s) { return s.bed_height.window_max; }},
    {"bed_window_range_m", [](const RunStatistics& s) { return s.bed_height.window_range; }},
};

std::vector<double> mean_of(const std::vector<std::vector<double>>& v) {
  std::vector<double> m(v.front().size(), 0.0);
  for (const auto& x : v)
    for (std::size_t i = 0; i < m.size(); ++i) m[i] += x[i] / static_cast<double>(v.size());
  return m;
}

// A distance between distributions: the row's seeds against the
// reference's mean, and the reference's seeds against each other (the
// scatter).
template <class Distance>
ScatterComparison compare_distributions(const std::vector<std::vector<double>>& row,
                                        const std::vector<std::vector<double>>& ref,
                                        Distance distance) {
  const std::vector<double> ref_mean = mean_of(ref);
  ScatterComparison c;
  for (const auto& x : row) c.error += distance(x, ref_mean) / static_cast<double>(row.size());
  c.value = c.error;
  for (std::size_t a = 0; a < ref.size(); ++a)
    for (std::size_t b = a + 1; b < ref.size(); ++b)
      c.scatter = std::max(c.scatter, distance(ref[a], ref[b]));
  return c;
}

template <class Field>
std::vector<std::vector<double>> each(const std::vector<RunStatistics>& runs, Field field) {
  std::vector<std::vector<double>> v;
  for (const RunStatistics& s : runs) v.push_back(s.*field);
  return v;
}

}  // namespace

std::vector<std::string> seed_figure_names() {
  std::vector<std::string> names;
  for (const Figure& f : kFigures) names.push_back(f.name);
  names.push_back("solids_pdf_l1");
  names.push_back("solids_profile_rms");
  return names;
}

std::vector<ScatterComparison> compare_seeds(const std::vector<RunStatistics>& runs,
                                             const std::vector<RunStatistics>& reference) {
  std::vector<ScatterComparison> figures;
  for (const Figure& f : kFigures) {
    std::vector<double> values, ref;
    for (const auto& s : runs) values.push_back(f.of(s));
    for (const auto& s : reference) ref.push_back(f.of(s));
    figures.push_back(compare_to_reference(values, ref));
  }
  const double bin = kPdfMax / kPdfBins;
  figures.push_back(compare_distributions(
      each(runs, &RunStatistics::solids_pdf), each(reference, &RunStatistics::solids_pdf),
      [&](const auto& a, const auto& b) { return l1_distance(a, b, bin); }));
  figures.push_back(compare_distributions(
      each(runs, &RunStatistics::solids_profile), each(reference, &RunStatistics::solids_profile),
      [](const auto& a, const auto& b) { return rms_difference(a, b); }));
  return figures;
}

double worst_ratio(const std::vector<ScatterComparison>& figures) {
  // a figure both reference seeds give alike (scatter 0: a frequency on the
  // same bin of the spectrum) has no ratio
  double worst = 0.0;
  for (const auto& f : figures)
    if (f.scatter > 0.0) worst = std::max(worst, f.error / f.scatter);
  return worst;
}

}  // namespace bubblebed
