#include "app/run_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "analysis/accuracy_errors.hpp"
#include "analysis/csv_table.hpp"
#include "analysis/spectrum.hpp"
#include "analysis/steady_analysis.hpp"
#include "app/run_series_file.hpp"
#include "render/series_reader.hpp"

namespace bubblebed {
namespace {

namespace fs = std::filesystem;

std::vector<double> steady_part(const Series& s, double step_s) {
  if (s.t_s.empty() || s.t_s.back() <= kSteadyStart)
    throw AnalysisError("the run ends before the steady part (t >= 2 s)");
  return resample_uniform(clip_to_window(s, kSteadyStart, s.t_s.back()), step_s).value;
}

SignalFigures figures(const std::vector<double>& v, double step_s) {
  SignalFigures f;
  double sum = 0.0, sum2 = 0.0;
  for (double x : v) sum += x;
  f.mean = sum / static_cast<double>(v.size());
  std::vector<double> centred(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    centred[i] = v[i] - f.mean;
    sum2 += centred[i] * centred[i];
  }
  f.std = std::sqrt(sum2 / static_cast<double>(v.size() - 1));
  const auto segment = static_cast<std::size_t>(std::lround(kWelchSegment / step_s));
  f.frequency_hz = v.size() >= segment ? welch_spectrum(centred, step_s, segment).dominant.frequency_hz
                                       : dominant_frequency(centred, step_s).frequency_hz;
  return f;
}

// The fields' solids fraction averaged across the bed per row, over the
// frames of the steady part, at the profile's heights (linear between the
// row centres, the nearest row beyond them).
std::vector<double> solids_profile(const fs::path& dir, int& frames) {
  std::vector<double> rows;
  double dy = 0.0;
  frames = 0;
  for (const render::SeriesEntry& e : render::read_pvd((dir / "fields.pvd").string())) {
    if (e.time < kSteadyStart) continue;
    const render::FieldData f = render::load_fields((dir / e.file).string());
    if (f.solids_fraction.empty()) throw AnalysisError(e.file + ": no solids_fraction array");
    rows.resize(static_cast<std::size_t>(f.ny), 0.0);
    dy = f.dy;
    for (int j = 0; j < f.ny; ++j)
      for (int i = 0; i < f.nx; ++i)
        rows[static_cast<std::size_t>(j)] += f.solids_fraction[static_cast<std::size_t>(i + f.nx * j)] / f.nx;
    ++frames;
  }
  if (frames == 0) throw AnalysisError((dir / "fields.pvd").string() + ": no frame at t >= 2 s");
  std::vector<double> profile(kProfileHeights);
  for (int k = 0; k < kProfileHeights; ++k) {
    const double z = (k + 0.5) * kProfileTop / kProfileHeights;
    const double r = std::clamp(z / dy - 0.5, 0.0, rows.size() - 1.0);
    const auto j = static_cast<std::size_t>(std::min(std::floor(r), rows.size() - 2.0));
    const double w = r - static_cast<double>(j);
    profile[static_cast<std::size_t>(k)] = ((1.0 - w) * rows[j] + w * rows[j + 1]) / frames;
  }
  return profile;
}

}  // namespace

RunStatistics run_statistics(const std::string& run_dir, double probe_height) {
  const fs::path dir(run_dir);
  std::vector<std::string> notes;
  const RunSeries run = read_run_series(dir / "diagnostics.csv", probe_height, notes);
  RunStatistics s;
  const std::vector<double> solids = steady_part(run.solids_fraction, run.step_s);
  s.solids_fraction = figures(solids, run.step_s);
  s.pressure = figures(steady_part(run.pressure, run.step_s), run.step_s);
  s.bed_height = figures(steady_part(run.bed_height_p99, run.step_s), run.step_s);
  s.solids_pdf = density_histogram(solids, 0.0, kPdfMax, kPdfBins);
  s.solids_profile = solids_profile(dir, s.field_frames);
  return s;
}

}  // namespace bubblebed
