#include "app/render_command.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "app/run_snapshot.hpp"

namespace bubblebed {

render::ParaViewScene paraview_scene(const Case& c) {
  render::ParaViewScene s;
  s.particle_diameter = c.particle_diameter;
  s.bubble_porosity = c.bubble_porosity;
  s.speed_max = c.frame_speed_max;
  s.bed_width = c.domain_width;
  s.view_height = c.frame_view_height > 0.0 ? std::min(c.frame_view_height, c.domain_height)
                                            : c.domain_height;
  return s;
}

int render_command(const Case& c, const std::string& run_dir, std::ostream& out,
                   std::ostream& err) {
  namespace fs = std::filesystem;
  if (!fs::exists(fs::path(run_dir) / "particles.pvd") && !fs::exists(fs::path(run_dir) / "fields.pvd")) {
    err << "error: render: no saved series in " << run_dir
        << " (particles.pvd, fields.pvd); run it with output_interval > 0\n";
    return 2;
  }
  Case framed = c;
  if (framed.frame_interval <= 0.0) framed.frame_interval = framed.output_interval;  // frames on
  if (const std::string problem = missing_movie_tool(framed); !problem.empty()) {
    err << "error: " << problem << "\n";
    return 2;
  }
  out << "render: wrote " << render::write_paraview_script(run_dir, paraview_scene(c))
      << " (paraview --script=" << render::kParaViewScriptFile << ")\n";
  const auto t0 = std::chrono::steady_clock::now();
  const render::OutputStats s = render::render_saved_series(run_dir, output_options(framed));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  char line[256];
  const double n = static_cast<double>(std::max(1L, s.frames_written));
  std::snprintf(line, sizeof line,
                "render: %ld frames in %.1f s: %.1f ms each drawing (render %.1f, read-back %.1f, "
                "PNG %.1f) into %s/frames\n",
                s.frames_written, wall, s.frame_ms.total_ms() / n, s.frame_ms.render_ms / n,
                s.frame_ms.readback_ms / n, s.frame_ms.encode_ms / n, run_dir.c_str());
  out << line;
  for (const auto& m : s.movies) out << "render: wrote " << m << "\n";
  for (const auto& note : s.notes) out << "render: " << note << "\n";
  return 0;
}

}  // namespace bubblebed
