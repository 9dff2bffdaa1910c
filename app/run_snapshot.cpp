#include "app/run_snapshot.hpp"

#include <cmath>

#include "solver/config/case_fields.hpp"

namespace bubblebed {
namespace {

// What the frames need: positions and the colour field of the particles,
// the grid porosity of the porosity scene.
struct FrameNeeds {
  bool particles = false, speed = false, local_porosity = false, porosity = false;
};

FrameNeeds frame_needs(const Case& c) {
  FrameNeeds n;
  for (const std::string& s : split_list(c.frame_scenes)) {
    if (s != "porosity") n.particles = true;
    if (s != "particles") n.porosity = true;
  }
  n.speed = n.particles && c.frame_colour == "speed";
  n.local_porosity = n.particles && c.frame_colour == "local_porosity";
  return n;
}

void copy_particles(const Simulation& s, const Case& c, bool series, const FrameNeeds& need,
                    render::ParticleData& d) {
  if (!series && !need.particles) return;  // a porosity frame only
  const Particles& p = s.particles();
  const auto want = [&](const char* field) { return series && output_field_selected(c, field); };
  d.time = s.time();
  d.diameter = c.particle_diameter;
  d.width = c.domain_width;
  d.height = c.domain_height;
  d.x = p.x;
  d.y = p.y;
  if (series) d.id = p.id;
  if (want("velocity") || need.speed) {
    d.vx = p.vx;
    d.vy = p.vy;
  }
  if (want("angular_velocity")) d.omega = p.omega;
  if (want("local_porosity") || need.local_porosity) d.local_porosity = p.local_porosity;
  if (want("drag")) {
    d.drag_x = p.drag_x;
    d.drag_y = p.drag_y;
  }
  if (want("contacts")) s.dem().contacts_per_particle(p, d.contacts);
}

void copy_fields(const Simulation& s, const Case& c, bool series, const FrameNeeds& need,
                 render::FieldData& d) {
  const Grid& g = s.grid();
  const auto want = [&](const char* field) { return series && output_field_selected(c, field); };
  d.time = s.time();
  d.nx = g.nx;
  d.ny = g.ny;
  d.dx = g.dx;
  d.dy = g.dy;
  const std::size_t n = g.cell_count();
  const CellField& eps = s.coupling().porosity();
  if (want("porosity") || want("bubble") || need.porosity) d.porosity.assign(eps.data(), eps.data() + n);
  if (want("solids_fraction")) {
    d.solids_fraction.resize(n);
    for (std::size_t k = 0; k < n; ++k) d.solids_fraction[k] = 1.0 - eps[k];
  }
  const auto centres = [&](const XFaceField& fx, const YFaceField& fy, std::vector<double>& cu,
                           std::vector<double>& cv) {
    cu.resize(n);
    cv.resize(n);
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        cu[i + g.nx * j] = 0.5 * (fx(i, j) + fx(i + 1, j));
        cv[i + g.nx * j] = 0.5 * (fy(i, j) + fy(i, j + 1));
      }
  };
  if (want("gas_velocity")) centres(s.gas().u(), s.gas().v(), d.gas_u, d.gas_v);
  if (want("pressure")) d.pressure.assign(s.gas().p().data(), s.gas().p().data() + n);
  if (want("beta")) {
    // the mean of the four faces of a cell
    std::vector<double> bu, bv;
    centres(s.coupling().beta_x(), s.coupling().beta_y(), bu, bv);
    d.beta.resize(n);
    for (std::size_t k = 0; k < n; ++k) d.beta[k] = 0.5 * (bu[k] + bv[k]);
  }
  if (want("particle_velocity")) {
    const GridPorosity& gp = s.coupling().grid_porosity();
    d.particle_u.assign(gp.particle_u().data(), gp.particle_u().data() + n);
    d.particle_v.assign(gp.particle_v().data(), gp.particle_v().data() + n);
  }
}

}  // namespace

long steps_per_interval(double interval, double dt) {
  // an interval of more than 1e15 steps (beyond any run, Case::validate())
  // is 1e15: the conversion stays defined
  return interval > 0.0 ? std::max(1L, std::lround(std::min(interval / dt, 1e15))) : 0;
}

OutputPlan output_plan(const Case& c) {
  return {steps_per_interval(c.output_interval, c.cfd_dt), steps_per_interval(c.frame_interval, c.cfd_dt)};
}

render::OutputOptions output_options(const Case& c) {
  render::OutputOptions o;
  o.series = c.output_interval > 0.0;
  o.frames = c.frame_interval > 0.0;
  if (o.frames)
    for (const std::string& s : split_list(c.frame_scenes)) o.scenes.push_back(render::scene_from_name(s));
  o.scene.width = c.frame_width;
  o.scene.height = c.frame_height;
  o.scene.colour_by = c.frame_colour == "speed" ? render::ParticleColour::speed
                                                : render::ParticleColour::local_porosity;
  o.scene.speed_max = c.frame_speed_max;
  o.scene.porosity_min = 0.4;
  o.scene.bubble_threshold = c.bubble_porosity;
  o.scene.view_height = c.frame_view_height;
  o.movie = c.movie_fps > 0;
  o.movie_fps = c.movie_fps;
  return o;
}

render::Snapshot take_snapshot(const Simulation& s, const Case& c, bool series, bool frame,
                               long frame_index) {
  render::Snapshot snap;
  snap.series = series;
  snap.frame = frame;
  snap.frame_index = frame_index;
  FrameNeeds need = frame ? frame_needs(c) : FrameNeeds{};
  copy_particles(s, c, series, need, snap.particles);
  const bool grid = need.porosity || (series && [&] {
    for (const char* f : kGridOutputFields) if (output_field_selected(c, f)) return true;
    return false;
  }());
  if (grid) copy_fields(s, c, series, need, snap.fields);
  return snap;
}

}  // namespace bubblebed
