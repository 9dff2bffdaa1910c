#include "render/analysis_plots.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "analysis/spectrum.hpp"
#include "analysis/spectrum_band.hpp"
#include "analysis/text_format.hpp"
#include "render/bubble_plots.hpp"
#include "render/plots.hpp"

namespace bubblebed::render {
namespace {

namespace fs = std::filesystem;

render::Series line(const std::string& name, const bubblebed::Series& s, LineStyle style,
                    double offset = 0.0) {
  render::Series out{name, s.t_s, s.value, style};
  for (double& v : out.y) v -= offset;
  return out;
}

render::Series spectrum_line(const std::string& name, const PowerSpectrum& p, double max_hz,
                             LineStyle style) {
  render::Series out{name, {}, {}, style};
  for (std::size_t k = 1; k < p.frequency_hz.size() && p.frequency_hz[k] <= max_hz; ++k)
    if (p.power[k] > 0.0) {
      out.x.push_back(p.frequency_hz[k]);
      out.y.push_back(p.power[k]);
    }
  return out;
}

// The spectrum over its peak at f >= min_hz: shapes of spectra whose
// normalisations differ, side by side.
render::Series normalised_line(const std::string& name, const PowerSpectrum& p, double min_hz,
                               double max_hz, LineStyle style) {
  double peak = 0.0;
  for (std::size_t k = 0; k < p.power.size(); ++k)
    if (p.frequency_hz[k] >= min_hz) peak = std::max(peak, p.power[k]);
  render::Series out{name, {}, {}, style};
  for (std::size_t k = 0; k < p.frequency_hz.size() && p.frequency_hz[k] <= max_hz; ++k)
    if (p.frequency_hz[k] >= min_hz && p.power[k] > 0.0) {
      out.x.push_back(p.frequency_hz[k]);
      out.y.push_back(p.power[k] / peak);
    }
  return out;
}

// The run's Welch spectrum of the pressure against the experiment's
// measured one, each over its peak; false when there is nothing to plot.
bool plot_measured_spectrum(const std::string& png, const RunAnalysis& analysis) {
  for (const SteadySignal& s : analysis.steady.signals) {
    if (s.welch.segments == 0 || std::isnan(s.measured_band.peak_hz)) continue;
    const std::string span = fixed(analysis.steady.start_s, 0) + "-" +
                             fixed(analysis.steady.end_s, 1) + " s";
    plot_lines(png, "Pressure spectrum at 45 mm against the experiment's, each over its peak",
               "frequency [Hz]", "power / the peak's [-]",
               {normalised_line("simulation, Welch, " + span, s.welch.spectrum,
                                s.welch.dominant.resolution_hz, 10.0, LineStyle::solid),
                normalised_line("experiment (van Wachem et al. 2001), its measured spectrum",
                                experiment_pressure_psd(), 0.0, 10.0, LineStyle::markers)});
    return true;
  }
  return false;
}

}  // namespace

std::vector<std::string> write_analysis_plots(const std::string& dir, const RunSeries& raw,
                                              const ExperimentSeries& experiment,
                                              const RunAnalysis& analysis) {
  std::vector<std::string> written;
  const auto path = [&](const char* name) {
    written.push_back((fs::path(dir) / name).string());
    return written.back();
  };
  const auto smooth = [](const bubblebed::Series& s) {
    return s.t_s.empty() ? s : moving_average(s, kRunSmoothing);
  };
  const std::string sim = "simulation (20 ms average)";
  // the experiment's series beside the run's, where the bed is the experiment's
  const auto with_experiment = [](std::vector<render::Series> lines, const bubblebed::Series& e) {
    if (!e.t_s.empty())
      lines.push_back(line("experiment (van Wachem et al. 2001)", e, LineStyle::markers));
    return lines;
  };
  std::vector<render::Series> heights = {line(sim + ", 99% height", smooth(raw.bed_height_p99), LineStyle::solid)};
  if (!raw.bed_height_profile.t_s.empty())
    heights.push_back(line(sim + ", profile surface", smooth(raw.bed_height_profile), LineStyle::dotted));
  plot_lines(path("bed_height.png"), "Bed height", "time [s]", "bed height [m]",
             with_experiment(heights, experiment.bed_height));

  const std::string probe = format_number("%.*g", 1e3 * raw.probe_height, 6) + " mm";
  plot_lines(path("solids_fraction.png"), "Solids fraction at " + probe, "time [s]",
             "solids fraction [-]",
             with_experiment({line(sim, smooth(raw.solids_fraction), LineStyle::solid)},
                             experiment.solids_fraction));

  // relative pressure: minus the mean over the paper's window 3-6 s
  const bubblebed::Series p = smooth(raw.pressure);
  const bubblebed::Series window = clip_to_window(p, 3.0, 6.0);
  const double mean = window.t_s.size() >= 2 ? window_stats(window).mean : 0.0;
  plot_lines(path("relative_pressure.png"), "Relative pressure at " + probe, "time [s]",
             "pressure - mean [Pa]",
             with_experiment({line(sim, p, LineStyle::solid, mean)}, experiment.relative_pressure));

  std::vector<render::Series> spectra;
  for (const SignalComparison& c : analysis.signals) {
    if (c.name.rfind("relative_pressure_", 0) != 0) continue;
    if (!c.run.spectrum.power.empty())
      spectra.push_back(spectrum_line("simulation, 3-6 s", c.run.spectrum, 20.0, LineStyle::solid));
    if (!c.experiment.spectrum.power.empty())
      spectra.push_back(
          spectrum_line("experiment, 3-6 s", c.experiment.spectrum, 20.0, LineStyle::dashed));
  }
  if (!spectra.empty())
    plot_spectrum(path("pressure_spectrum.png"), "Power spectrum of the relative pressure at 45 mm",
                  "power [Pa^2 per bin]", spectra);
  else
    written.pop_back();
  if (!plot_measured_spectrum(path("pressure_psd.png"), analysis)) written.pop_back();
  for (const std::string& png : write_bubble_plots(dir, analysis.bubbles)) written.push_back(png);
  return written;
}

}  // namespace bubblebed::render
