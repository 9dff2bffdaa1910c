#include "analysis/spectrum_band.hpp"

#include <sstream>
#include <stdexcept>

#include "analysis/csv_table.hpp"
#include "analysis/experiment.hpp"
#include "analysis/text_format.hpp"

namespace bubblebed {
namespace {

// The frequency between points a and b where the power equals `level`.
double crossing(const std::vector<double>& f, const std::vector<double>& p, std::size_t a,
                std::size_t b, double level) {
  return f[a] + (level - p[a]) * (f[b] - f[a]) / (p[b] - p[a]);
}

}  // namespace

SpectrumBand half_maximum_band(const std::vector<double>& f_hz, const std::vector<double>& power,
                               double min_hz) {
  if (f_hz.size() != power.size() || f_hz.size() < 3)
    throw std::invalid_argument("half_maximum_band: needs 3 or more (f, power) points");
  for (std::size_t k = 1; k < f_hz.size(); ++k)
    if (!(f_hz[k] > f_hz[k - 1]))
      throw std::invalid_argument("half_maximum_band: frequencies not increasing");
  std::size_t first = 0;
  while (first < f_hz.size() && f_hz[first] < min_hz) ++first;
  if (first == f_hz.size()) return {};
  std::size_t peak = first;
  for (std::size_t k = first; k < power.size(); ++k)
    if (power[k] > power[peak]) peak = k;
  SpectrumBand b;
  b.peak_hz = f_hz[peak];
  const double half = 0.5 * power[peak];
  for (std::size_t k = peak; k > first; --k)
    if (power[k - 1] <= half) {
      b.low_hz = crossing(f_hz, power, k - 1, k, half);
      break;
    }
  for (std::size_t k = peak; k + 1 < power.size(); ++k)
    if (power[k + 1] <= half) {
      b.high_hz = crossing(f_hz, power, k, k + 1, half);
      break;
    }
  return b;
}

std::string band_text(const SpectrumBand& b) {
  const auto edge = [](double f) { return std::isnan(f) ? std::string("-") : fixed(f, 2); };
  return edge(b.low_hz) + "-" + edge(b.high_hz);
}

PowerSpectrum experiment_pressure_psd() {
  const std::string label = "cases/reference/vanwachem2001/pressure_psd.csv (embedded)";
  std::istringstream in(embedded_reference_csv("pressure_psd.csv"));
  const CsvTable table = read_csv(in, label);
  const std::vector<double>* f = table.find("f_Hz");
  const std::vector<double>* p = table.find("psd_Pa2_per_Hz");
  if (!f || !p) throw AnalysisError(label + ": no columns f_Hz and psd_Pa2_per_Hz");
  PowerSpectrum s;
  s.frequency_hz = *f;
  s.power = *p;
  return s;
}

SpectrumBand welch_band(const WelchSpectrum& w) {
  if (w.segments == 0) return {};
  SpectrumBand b = half_maximum_band(w.spectrum.frequency_hz, w.spectrum.power,
                                     w.dominant.resolution_hz);
  b.peak_hz = w.dominant.frequency_hz;
  return b;
}

}  // namespace bubblebed
