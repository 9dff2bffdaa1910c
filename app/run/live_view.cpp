#include "app/run/live_view.hpp"

#include <cstdio>
#include <filesystem>

#include "solver/run/diagnostics.hpp"

namespace bubblebed {

std::string live_refusal(const Case& c) {
  if (c.frame_interval > 0.0) return "";
  return "--live shows the run's frames, and frame_interval = 0 draws none: give "
         "--frame_interval (0.02 s draws 50 frames per simulated second)";
}

render::LiveSetup live_setup(const Case& c) {
  render::LiveSetup s;
  s.run_dir = c.run_dir;
  s.title = c.run_dir;
  s.diagnostics = (std::filesystem::path(c.run_dir) / "diagnostics.csv").string();
  s.time_column = diagnostics_column_name("time", c.probe_height);
  s.end_time = c.end_time;
  constexpr double kCentimetresPerMetre = 100.0;
  char pressure[64];
  std::snprintf(pressure, sizeof pressure, "Pressure at %g mm", 1e3 * c.probe_height);
  s.traces = {{diagnostics_column_name("bed_height_p99", c.probe_height), "Bed height", "cm",
               kCentimetresPerMetre},
              {diagnostics_column_name("pressure_probe", c.probe_height), pressure, "Pa", 1.0}};
  return s;
}

LiveEnding live_ending(const RunResult& r, double time) {
  char at[64];
  std::snprintf(at, sizeof at, "t = %.4g s", time);
  switch (r.end) {
    case RunEnd::finished:
      return {render::LiveEnd::finished, std::string("The run has finished at ") + at + "."};
    case RunEnd::stopped:
      return {render::LiveEnd::stopped, "A guard stopped the run: " + r.guard};
    case RunEnd::interrupted:
      return {render::LiveEnd::interrupted,
              std::string("The run was interrupted at ") + at +
                  "; its state is saved, and bubblebed run --restart continues it."};
    case RunEnd::output_failed:
      break;
  }
  return {render::LiveEnd::failed, std::string("The run stopped at ") + at + ": " + r.guard};
}

}  // namespace bubblebed
