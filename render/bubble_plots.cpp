#include "render/bubble_plots.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "analysis/bubble_correlations.hpp"
#include "render/plots.hpp"

namespace bubblebed::render {
namespace {

namespace fs = std::filesystem;

void size_plot(const std::string& path, const BubbleStatistics& b) {
  Series sim{"simulation: mean D_b of the sightings in 1 cm of height", {}, {}, LineStyle::markers};
  Series darton{"Darton et al. 1977 (3D, porous plate)", {}, {}, LineStyle::solid};
  for (const SizeAtHeight& s : b.sizes) {
    sim.x.push_back(s.height_m);
    sim.y.push_back(s.mean_diameter_m);
    if (std::isnan(s.darton_m)) continue;
    darton.x.push_back(s.height_m);
    darton.y.push_back(s.darton_m);
  }
  std::vector<Series> series{sim};
  if (!darton.x.empty()) series.push_back(darton);
  plot_scatter(path, "Bubble size against height", "height of the centroid [m]",
               "equivalent diameter D_b [m]", series, false);
}

void rise_plot(const std::string& path, const BubbleStatistics& b) {
  const BubbleConditions& c = b.conditions;
  Series sim{"simulation: tracks (least-squares rise)", {}, {}, LineStyle::markers};
  double d_max = 0.0;
  for (const BubbleRise& r : b.rises) {
    sim.x.push_back(r.diameter_m);
    sim.y.push_back(r.velocity_m_s);
    d_max = std::max(d_max, r.diameter_m);
  }
  const auto curve = [&](const std::string& name, double k, double extra, LineStyle style) {
    Series s{name, {}, {}, style};
    for (int i = 1; i <= 40; ++i) {
      const double d = d_max * i / 40.0;
      s.x.push_back(d);
      s.y.push_back(isolated_rise_velocity(k, d, c.gravity) + extra);
    }
    return s;
  };
  const double excess = std::max(0.0, c.inlet_velocity - c.minimum_fluidization);
  plot_scatter(path, "Bubble rise velocity", "equivalent diameter D_b [m]",
               "rise velocity u_b [m/s]",
               {sim, curve("0.5 sqrt(g D_b): 2D (Pyle & Harrison 1967)", kRiseCoefficient2D, 0.0,
                           LineStyle::solid),
                curve("0.711 sqrt(g D_b): 3D", kRiseCoefficient3D, 0.0, LineStyle::dashed),
                curve("2D + (U - U_mf) (Davidson & Harrison)", kRiseCoefficient2D, excess,
                      LineStyle::dotted)},
               false);
}

}  // namespace

std::vector<std::string> write_bubble_plots(const std::string& dir, const BubbleStatistics& b) {
  std::vector<std::string> written;
  if (!b.present) return written;
  if (!b.sizes.empty()) {
    written.push_back((fs::path(dir) / "bubble_sizes.png").string());
    size_plot(written.back(), b);
  }
  if (!b.rises.empty()) {
    written.push_back((fs::path(dir) / "bubble_rise.png").string());
    rise_plot(written.back(), b);
  }
  return written;
}

}  // namespace bubblebed::render
