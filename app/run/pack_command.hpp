// `bubblebed pack`: insert, settle and checkpoint the bed of a case.
#pragma once

#include <ostream>

#include "app/command/command.hpp"
#include "solver/config/case.hpp"
#include "solver/dem/dem.hpp"
#include "solver/dem/particles.hpp"
#include "solver/spheres/sphere_dem.hpp"
#include "solver/spheres/spheres.hpp"
#include "solver/run/module_parameters.hpp"

namespace bubblebed {

// Packs the bed and writes c.pack_file (m = module_parameters(c)); throws
// PackingError when it cannot be placed, RunFailed when it does not settle.
void pack_bed(const Case& c, const ModuleParameters& m, std::ostream& out, std::ostream& err);

// Throws BadInput when c.pack_file was packed with other values of the keys
// that change the packed bed (pack_seed, particle_count, ...), naming them.
void refuse_another_packing(const Case& c);

// A note on out for each key that changes only the packing's step (cfd_dt,
// dem_dt) and differs between c and the case c.pack_file was packed with.
void note_packing_steps(const Case& c, std::ostream& out);

// Loads c.pack_file into p and dem, packing first if the file is absent;
// refuses a file packed with another case (refuse_another_packing).
// The discs' only: a case of spheres is refused, naming the key.
void load_or_pack(const Case& c, const ModuleParameters& m, Particles& p, Dem& dem,
                  std::ostream& out, std::ostream& err);
// The sphere mode's (particles = "spheres").
void load_or_pack(const Case& c, const ModuleParameters& m, Spheres& s, SphereDem& dem,
                  std::ostream& out, std::ostream& err);

class PackCommand : public Command {
 public:
  CLI::App* add_to(CLI::App& app, Case& c) override;
  ExitCode run(const Case& c, std::ostream& out, std::ostream& err) override;

 private:
  bool overwrite_ = false;
};

}  // namespace bubblebed
