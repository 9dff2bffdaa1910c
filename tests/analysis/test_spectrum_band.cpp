// The peak and half-maximum band of a spectrum (analysis/spectrum_band.hpp):
// a Lorentzian's band in closed form, and the experiment's measured
// pressure spectrum as its reference note gives it.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/spectrum_band.hpp"

using namespace bubblebed;

// P(f) = 1 / (1 + ((f - f0) / g)^2) is half its peak at f0 -+ g exactly.
TEST(SpectrumBand, ALorentzianIsHalfItsPeakOneWidthEitherSide) {
  std::vector<double> f, p;
  for (int k = 0; k <= 2000; ++k) {
    f.push_back(0.005 * k);
    p.push_back(1.0 / (1.0 + std::pow((f.back() - 2.5) / 0.4, 2)));
  }
  const SpectrumBand b = half_maximum_band(f, p);
  EXPECT_DOUBLE_EQ(b.peak_hz, 2.5);
  EXPECT_NEAR(b.low_hz, 2.1, 1e-4);  // linear between points 5 mHz apart
  EXPECT_NEAR(b.high_hz, 2.9, 1e-4);
}

// A spectrum still above half its peak at the last point has no upper edge,
// and the points below min_hz (a mean's leak at 0 Hz) are not its peak.
TEST(SpectrumBand, AnEdgeOutsideTheDataIsNaNAndTheLeakBelowMinHzIsSkipped) {
  const std::vector<double> f = {0.0, 1.0, 2.0, 3.0, 4.0};
  const std::vector<double> p = {100.0, 1.0, 4.0, 3.0, 2.5};
  const SpectrumBand b = half_maximum_band(f, p, 0.5);
  EXPECT_DOUBLE_EQ(b.peak_hz, 2.0);
  EXPECT_NEAR(b.low_hz, 1.0 + (2.0 - 1.0) / 3.0, 1e-12);  // P = 2 between 1 and 4
  EXPECT_TRUE(std::isnan(b.high_hz));
  EXPECT_THROW(half_maximum_band({1.0, 0.5, 2.0}, {1.0, 2.0, 1.0}), std::invalid_argument);
}

// cases/reference/vanwachem2001/README.md: the peak at 2.42 Hz, the band
// above half of it from about 1.95 to 3.0 Hz.
TEST(SpectrumBand, TheExperimentsPressureSpectrumPeaksAt242Hz) {
  const PowerSpectrum psd = experiment_pressure_psd();
  ASSERT_GT(psd.frequency_hz.size(), 50u);
  const SpectrumBand b = half_maximum_band(psd.frequency_hz, psd.power);
  EXPECT_NEAR(b.peak_hz, 2.42, 0.01);
  EXPECT_NEAR(b.low_hz, 1.95, 0.05);
  EXPECT_NEAR(b.high_hz, 3.0, 0.05);
}
