// The peak of a power spectrum and its band above half the peak's power:
// how a run's pressure spectrum is compared with the experiment's measured
// one (cases/reference/vanwachem2001/pressure_psd.csv, docs/validation.md).
// The experiment's figure does not say how its spectrum was normalised, so
// only the shape is compared: the peak's frequency and the band's edges.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "analysis/spectrum.hpp"

namespace bubblebed {

struct SpectrumBand {
  double peak_hz = NAN;   // the largest power's frequency
  double low_hz = NAN;    // where the power first falls to half the peak's, below it
  double high_hz = NAN;   // and above it; NaN where it never does within the data
};

// The band of a spectrum given at increasing frequencies (any spacing,
// power > 0): the edges interpolated linearly between the points that
// straddle half the peak power. Points below min_hz are left out (the
// mean's leak at 0 Hz). Throws std::invalid_argument on fewer than 3 points
// or unsorted frequencies.
SpectrumBand half_maximum_band(const std::vector<double>& f_hz, const std::vector<double>& power,
                               double min_hz = 0.0);

// "1.91-2.98" [Hz], an edge outside the data "-".
std::string band_text(const SpectrumBand& b);

// The experiment's pressure spectrum, parsed from the embedded copy.
PowerSpectrum experiment_pressure_psd();

// The run's pressure band, from the Welch spectrum of its steady part, with
// the peak refined as the Welch peak is (spectrum.hpp).
SpectrumBand welch_band(const WelchSpectrum& w);

}  // namespace bubblebed
