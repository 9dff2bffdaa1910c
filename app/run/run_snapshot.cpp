#include "app/run/run_snapshot.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "render/output_fields.hpp"

namespace bubblebed {
namespace {

// What the frames need: positions and the colour field of the particles,
// the grid porosity of the porosity scene.
struct FrameNeeds {
  bool particles = false, speed = false, local_porosity = false, porosity = false;
};

FrameNeeds frame_needs(const render::OutputOptions& o) {
  FrameNeeds n;
  for (render::Scene s : o.scenes) {
    if (s != render::Scene::porosity) n.particles = true;
    if (s != render::Scene::particles) n.porosity = true;
  }
  n.speed = n.particles && o.scene.colour_by == render::ParticleColour::speed;
  n.local_porosity = n.particles && o.scene.colour_by == render::ParticleColour::local_porosity;
  return n;
}

// The particle fields asked for, as a view on the solver's arrays (the
// snapshot copies it).
render::ParticleData copy_particles(const Simulation& s, const render::OutputSelection* series,
                                    const FrameNeeds& need) {
  if (!series && !need.particles) return {};  // a porosity frame only
  const Particles& p = s.particles();
  const auto want = [&](const char* field) { return series && series->has(field); };
  render::ParticleFrame f;
  f.time = s.time();
  f.n = p.size();
  f.diameter = s.dem().diameter();
  f.width = s.grid().width;
  f.height = s.grid().height;
  f.x = p.x.data();
  f.y = p.y.data();
  if (series) f.id = p.id.data();
  if (want("velocity") || need.speed) {
    f.vx = p.vx.data();
    f.vy = p.vy.data();
  }
  if (const Spheres* spheres = s.spheres()) {  // across the gap, from the back plate
    f.z = spheres->z.data();
    if (f.vx) f.vz = spheres->vz.data();
  }
  if (want("angular_velocity")) f.omega = p.omega.data();
  if (want("local_porosity") || need.local_porosity) f.local_porosity = p.local_porosity.data();
  if (want("drag")) {
    f.drag_x = p.drag_x.data();
    f.drag_y = p.drag_y.data();
  }
  std::vector<int> contacts;
  if (want(render::kContactsField) && !s.spheres()) {  // the discs' contact count
    s.dem().contacts_per_particle(p, contacts);
    f.contacts = contacts.data();
  }
  return render::owning(f);
}

// The grid fields asked for: views on the solver's cell fields, and the
// derived ones (1 - eps, face values at the centres) made here.
render::FieldData copy_fields(const Simulation& s, const render::OutputSelection* series,
                              const FrameNeeds& need) {
  const Grid& g = s.grid();
  const auto want = [&](const char* field) { return series && series->has(field); };
  const std::size_t n = g.cell_count();
  const CellField& eps = s.coupling().porosity();
  render::FieldFrame f;
  f.time = s.time();
  f.nx = g.nx;
  f.ny = g.ny;
  f.dx = g.dx;
  f.dy = g.dy;
  if (want("porosity") || want(render::kBubbleField) || need.porosity) f.porosity = eps.data();
  CellField solids, gas_u, gas_v, beta_u, beta_v, beta;  // made only when asked for
  if (want("solids_fraction")) {
    solids = CellField(g);
    for (std::size_t k = 0; k < n; ++k) solids[k] = 1.0 - eps[k];
    f.solids_fraction = solids.data();
  }
  if (want("gas_velocity")) {
    gas_u = gas_v = CellField(g);
    face_values_at_centres(s.gas().u(), s.gas().v(), gas_u, gas_v);
    f.gas_u = gas_u.data();
    f.gas_v = gas_v.data();
  }
  if (want("pressure")) f.pressure = s.gas().p().data();
  if (want("beta")) {
    // the mean of the four faces of a cell
    beta_u = beta_v = beta = CellField(g);
    face_values_at_centres(s.coupling().beta_x(), s.coupling().beta_y(), beta_u, beta_v);
    for (std::size_t k = 0; k < n; ++k) beta[k] = 0.5 * (beta_u[k] + beta_v[k]);
    f.beta = beta.data();
  }
  if (want("particle_velocity")) {
    const GridPorosity& gp = s.coupling().grid_porosity();
    f.particle_u = gp.particle_u().data();
    f.particle_v = gp.particle_v().data();
  }
  return render::owning(f);
}

}  // namespace

OutputPlan output_plan(const Case& c) {
  OutputPlan p;
  p.series_every = steps_per_interval(c.output_interval, c.cfd_dt);
  p.frame_every = steps_per_interval(c.frame_interval, c.cfd_dt);
  // the steps at or after frame_start and at or before frame_end, to a
  // millionth of a step (0.1 / 5e-5 is 1999.9999999999998)
  constexpr double kStepTolerance = 1e-6;
  p.frame_first = static_cast<long>(std::ceil(c.frame_start / c.cfd_dt - kStepTolerance));
  if (c.frame_end > 0.0)
    p.frame_last = static_cast<long>(std::floor(c.frame_end / c.cfd_dt + kStepTolerance));
  return p;
}

render::OutputOptions output_options(const Case& c) {
  render::OutputOptions o;
  o.series = c.output_interval > 0.0;
  o.fields = render::OutputSelection::parse("output_fields", c.output_fields);
  o.frames = c.frame_interval > 0.0;
  const std::vector<render::Scene> scenes =
      list_from_names(render::kScenes, "frame_scenes", c.frame_scenes);
  if (o.frames) o.scenes = scenes;
  o.scene.width = c.frame_width;
  o.scene.height = c.frame_height;
  o.scene.colour_by = from_name(render::kParticleColours, "frame_colour", c.frame_colour);
  o.scene.speed_max = c.frame_speed_max;
  o.scene.porosity_min = 0.4;
  o.scene.bubble_threshold = c.bubble_porosity;
  o.scene.view_height = c.frame_view_height;
  o.frame_span = {c.frame_start, c.frame_end};
  o.movie = c.movie_fps > 0;
  o.movie_fps = c.movie_fps;
  o.movie_formats = list_from_names(render::kMovieFormats, "movie_formats", c.movie_formats);
  for (std::size_t k = 0; k < o.movie_formats.size(); ++k)
    if (std::count(o.movie_formats.begin(), o.movie_formats.begin() + k, o.movie_formats[k]) > 0)
      throw CaseError("movie_formats = \"" + c.movie_formats + "\" names " +
                      name_of(render::kMovieFormats, o.movie_formats[k]) +
                      " twice: list each of " + names_of(render::kMovieFormats) + " once");
  return o;
}

std::string missing_movie_tool(const Case& c) {
  const render::OutputOptions o = output_options(c);
  if (!o.frames || !o.movie) return "";
  return render::movie_tool_problem(o.movie_formats, render::find_ffmpeg());
}

render::Snapshot take_snapshot(const Simulation& s, const render::OutputOptions& o, bool series,
                               bool frame, long frame_index) {
  render::Snapshot snap;
  snap.series = series;
  snap.frame = frame;
  snap.frame_index = frame_index;
  snap.time = s.time();
  const FrameNeeds need = frame ? frame_needs(o) : FrameNeeds{};
  const render::OutputSelection* fields = series ? &o.fields : nullptr;
  snap.particles = copy_particles(s, fields, need);
  if (need.porosity || (series && o.fields.any_grid_field()))
    snap.fields = copy_fields(s, fields, need);
  return snap;
}

}  // namespace bubblebed
