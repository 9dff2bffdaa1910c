#include "app/run/pack_command.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <functional>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "app/case/case_options.hpp"
#include "app/run/progress.hpp"
#include "app/run/restart_case.hpp"
#include "solver/config/derived.hpp"
#include "solver/config/startup_report.hpp"
#include "solver/measures/bed_height.hpp"
#include "solver/run/checkpoint.hpp"
#include "solver/coupling/sphere_projection.hpp"
#include "solver/run/packing.hpp"
#include "solver/run/sphere_packing.hpp"
#include "solver/run/thread_governor.hpp"

namespace bubblebed {

namespace {

// The settling's progress line, its ETA from the recent exponential decay
// rate of the kinetic energy; the threads follow the free cores.
class SettleReport {
 public:
  SettleReport(const Case& c, std::ostream& err)
      : c_(c), progress_(err), governor_(governed_threads(c.threads)) {}

  void operator()(const SettleProgress& s) {
    governor_.poll();
    if (!progress_.due()) return;
    const double rate = (last_ke_ > 0.0 && s.kinetic_per_particle < last_ke_)
                            ? std::log(last_ke_ / s.kinetic_per_particle) / (s.time - last_t_)
                            : 0.0;
    last_t_ = s.time;
    last_ke_ = s.kinetic_per_particle;
    const double speed = speed_of_.update(progress_, s.time);  // simulated s per wall s
    char line[200];
    if (std::isnan(speed) || rate <= 0.0) {
      std::snprintf(line, sizeof line, "pack: t = %.3f s  KE/particle = %.2e J  (measuring)",
                    s.time, s.kinetic_per_particle);
    } else {
      const double t_left =
          std::max(0.0, std::log(s.kinetic_per_particle / c_.pack_ke_threshold) / rate);
      const double at_most = (c_.pack_max_time - s.time) / speed;
      const double eta = std::max(std::max(0.0, c_.pack_min_time - s.time), t_left) / speed;
      std::snprintf(line, sizeof line,
                    "pack: t = %.3f s  KE/particle = %.2e J  %.0f steps/s  ETA %.0f s "
                    "(at most %.0f s)",
                    s.time, s.kinetic_per_particle, s.steps / progress_.elapsed(),
                    std::min(eta, at_most), at_most);
    }
    progress_.print(line);
  }
  void end() { progress_.end(); }
  double elapsed() const { return progress_.elapsed(); }

 private:
  const Case& c_;
  Progress progress_;
  WarmRate speed_of_;
  ThreadGovernor governor_;
  double last_t_ = 0.0, last_ke_ = 0.0;
};

void refuse_unsettled(const Case& c, const SettleResult& res) {
  if (res.settled) return;
  std::ostringstream m;
  m << "pack: not settled after pack_max_time = " << c.pack_max_time
    << " s (KE/particle = " << res.kinetic_per_particle << " J > pack_ke_threshold = "
    << c.pack_ke_threshold << " J); no pack file written";
  throw RunFailed(m.str());  // the case is valid; its bed did not come to rest
}

void make_parent_dir(const std::string& file) {
  const std::filesystem::path path(file);
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
}

// The sphere mode's packing: inserted in the slab, settled, written.
void pack_spheres(const Case& c, const ModuleParameters& m, std::ostream& out, std::ostream& err) {
  Spheres s = insert_random_spheres(m.packing, c.plate_gap);
  SphereDem dem(m.spheres, s.size());
  out << "pack: inserted " << s.size() << " spheres between the plates (seed " << c.pack_seed
      << "); settling until KE/particle < " << c.pack_ke_threshold << " J\n";
  SettleReport report(c, err);
  const SettleResult res = settle_spheres(m.packing, dem, s, std::ref(report));
  report.end();
  refuse_unsettled(c, res);
  make_parent_dir(c.pack_file);
  Particles plane;
  project_onto_plane(s, plane);
  write_checkpoint(c.pack_file, m.checkpoint, s, dem, {res.time, res.steps}, nullptr, plane);
  const double r = 0.5 * c.particle_diameter;
  const double h99 = bed_height_percentile(plane, r, 0.99);
  const double volume = s.size() * M_PI / 6.0 * std::pow(c.particle_diameter, 3);
  char line[256];
  std::snprintf(line, sizeof line,
                "pack: settled in %.3f s simulated (%ld steps, %.1f s wall); bed height %.4f m "
                "(top), %.4f m (99%%), mean solids fraction below it %.3f; largest overlap "
                "%.3f%% of d_p\n",
                res.time, res.steps, report.elapsed(), bed_height_top(plane, r), h99,
                volume / (c.domain_width * c.plate_gap * h99),
                100.0 * dem.max_overlap(s) / c.particle_diameter);
  out << line << "pack: wrote " << c.pack_file << "\n";
}

}  // namespace

void pack_bed(const Case& c, const ModuleParameters& m, std::ostream& out, std::ostream& err) {
  report_derived(c, m.derived, out);
  if (m.particles == ParticleKind::spheres) return pack_spheres(c, m, out, err);
  Particles p = insert_random(m.packing);
  Dem dem(m.dem, p.size());
  out << "pack: inserted " << p.size() << " particles (seed " << c.pack_seed
      << "); settling until KE/particle < " << c.pack_ke_threshold << " J\n";
  SettleReport report(c, err);  // the threads as a run's
  const SettleResult res = settle(m.packing, dem, p, std::ref(report));
  report.end();
  refuse_unsettled(c, res);
  make_parent_dir(c.pack_file);
  write_checkpoint(c.pack_file, m.checkpoint, p, dem, {res.time, res.steps});
  const double r = 0.5 * c.particle_diameter;
  const double h_top = bed_height_top(p, r);
  char line[256];
  std::snprintf(line, sizeof line,
                "pack: settled in %.3f s simulated (%ld steps, %.1f s wall); bed height %.4f m "
                "(top), %.4f m (99%%), area fraction %.3f; largest overlap %.3f%% of d_p\n",
                res.time, res.steps, report.elapsed(), h_top, bed_height_percentile(p, r, 0.99),
                area_fraction_below(p, r, c.domain_width, h_top),
                100.0 * dem.max_overlap(p) / c.particle_diameter);
  out << line << "pack: wrote " << c.pack_file << "\n";
}

namespace {
void pack_if_absent(const Case& c, const ModuleParameters& m, std::ostream& out,
                    std::ostream& err) {
  if (!std::filesystem::exists(c.pack_file)) {
    out << "no pack file " << c.pack_file << ": packing first\n";
    pack_bed(c, m, out, err);
  }
  refuse_another_packing(c);
  note_packing_steps(c, out);
}
}  // namespace

void load_or_pack(const Case& c, const ModuleParameters& m, Particles& p, Dem& dem,
                  std::ostream& out, std::ostream& err) {
  if (m.particles != ParticleKind::discs)
    throw BadInput("particles = \"" + c.particles +
                   "\": this command takes the discs; bubblebed pack and bubblebed run take "
                   "the spheres (docs/model.md#the-sphere-mode)");
  pack_if_absent(c, m, out, err);
  read_checkpoint(c.pack_file, m.checkpoint, p, dem);
}

void load_or_pack(const Case& c, const ModuleParameters& m, Spheres& s, SphereDem& dem,
                  std::ostream& out, std::ostream& err) {
  pack_if_absent(c, m, out, err);
  Particles plane;
  read_checkpoint(c.pack_file, m.checkpoint, s, dem, nullptr, plane);
}

void refuse_another_packing(const Case& c) {
  const std::string made_with = read_checkpoint_info(c.pack_file).case_toml;
  if (made_with.empty()) return;  // version 3: the fingerprint alone checks it
  const std::vector<RestartDifference> diffs = packing_differences(made_with, c, Packing::changes);
  if (diffs.empty()) return;
  std::string said;
  for (const RestartDifference& d : diffs)
    said += "\n  " + d.key + " = " + d.run_value + " in it, " + d.given_value + " in the case";
  throw BadInput("pack_file = " + c.pack_file + " holds a bed packed with another case:" + said +
                 "\nGive another --pack_file (it is packed first), or remove " + c.pack_file +
                 " to pack it again");
}

void note_packing_steps(const Case& c, std::ostream& out) {
  const std::string made_with = read_checkpoint_info(c.pack_file).case_toml;
  if (made_with.empty()) return;
  for (const RestartDifference& d : packing_differences(made_with, c, Packing::numerics))
    out << "note: " << c.pack_file << " was settled with " << d.key << " = " << d.run_value
        << " (the case has " << d.given_value << "): the same bed, packed with another step\n";
}

CLI::App* PackCommand::add_to(CLI::App& app, Case& c) {
  CLI::App* pack = add_case_command(app, "pack", "Insert and settle the bed, write pack_file", c);
  pack->add_flag("--overwrite", overwrite_, "replace a pack_file that is there already");
  return pack;
}

ExitCode PackCommand::run(const Case& c, std::ostream& out, std::ostream& err) {
  if (std::filesystem::exists(c.pack_file) && !overwrite_)
    throw BadInput("pack_file = " + c.pack_file + " is there already: --overwrite replaces it "
                   "(the runs packed from it keep their own copy of the bed), or give another "
                   "--pack_file");
  pack_bed(c, module_parameters(c), out, err);
  return ExitCode::ok;
}

}  // namespace bubblebed
