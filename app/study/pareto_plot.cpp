#include "app/study/pareto_plot.hpp"

#include <cmath>
#include <cstdio>
#include <map>

#include "render/plots.hpp"

namespace bubblebed {

namespace fs = std::filesystem;

namespace {

// The knobs as the Pareto plots group them (seven colours); the chaos
// floor is not a setting and is left out.
const std::pair<const char*, const char*> kPlotGroups[] = {
    {"cfd_dt", "gas step cfd_dt"},
    {"dem_dt", "DEM step dem_dt"},
    {"grid", "grid"},
    {"local_porosity_interval", "kernel-sum interval"},
    {"gas_mass_tolerance", "SIMPLER tolerance"},
    {"gas_convection", "van Leer; double kernel; overlapped"},
    {"kernel_precision", "van Leer; double kernel; overlapped"},
    {"step_order", "van Leer; double kernel; overlapped"},
    {"default", "default, combined, presets"},
    {"combined", "default, combined, presets"},
    {"preset", "default, combined, presets"},
};

}  // namespace

std::vector<render::Series> pareto_series(const ParetoPoints& points, bool log_y) {
  std::map<std::string, render::Series> by_knob;
  for (const auto& [row, xy] : points) {
    if (!(xy.second > 0.0) || !std::isfinite(xy.second) || !std::isfinite(xy.first)) continue;
    const char* group = nullptr;
    for (const auto& [knob, name] : kPlotGroups)
      if (std::string(knob) == row->value.knob) group = name;
    if (!group) continue;
    render::Series& s = by_knob[group];
    s.name = group;
    s.style = render::LineStyle::markers;
    s.x.push_back(xy.first);
    s.y.push_back(xy.second);
    s.labels.push_back(row->name);  // which row of its group each point is
  }
  std::vector<render::Series> series;
  for (auto& [knob, s] : by_knob) series.push_back(s);
  if (series.empty()) return series;
  if (!log_y) {  // the ratio 1: the reference's own seed scatter
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& s : series)
      for (double x : s.x) {
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
    series.push_back({"the reference's seed scatter", {lo, hi}, {1.0, 1.0},
                      render::LineStyle::dashed});
  }
  return series;
}

void plot_pareto(const fs::path& file, const std::string& title, const std::string& y_label,
                 const ParetoPoints& points, bool log_y) {
  const std::vector<render::Series> series = pareto_series(points, log_y);
  if (series.empty()) return;
  render::plot_scatter(file.string(), title, "wall time per simulated second [s]", y_label, series,
                       log_y);
}

}  // namespace bubblebed
