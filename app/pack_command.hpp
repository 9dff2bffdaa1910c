// `bubblebed pack`: insert, settle and checkpoint the bed of a case.
#pragma once

#include <ostream>

#include "solver/config/case.hpp"
#include "solver/dem/dem.hpp"
#include "solver/dem/particles.hpp"
#include "solver/run/module_parameters.hpp"

namespace bubblebed {

// Packs the bed and writes c.pack_file (m = module_parameters(c)).
// Returns the process exit code.
int pack_command(const Case& c, const ModuleParameters& m, std::ostream& out, std::ostream& err);

// Loads c.pack_file into p and dem, packing first if the file is absent.
void load_or_pack(const Case& c, const ModuleParameters& m, Particles& p, Dem& dem,
                  std::ostream& out, std::ostream& err);


}  // namespace bubblebed
