// `bubblebed bench dem`: ns per particle-step of the settled bed;
// `bubblebed bench pair`: two runs side by side against one alone
// (bench_pair.hpp).
#pragma once

#include <ostream>
#include <string>

#include "app/command/command.hpp"

namespace bubblebed {

// Times `repeats` runs of `steps` DEM steps for 1 and 2 threads; prints the
// median, min and max ns per particle-step. The sphere mode's with
// lammps_dir: the settled spheres as LAMMPS input there too
// (lammps_inputs.hpp).
ExitCode bench_dem(const Case& c, long steps, int repeats, std::ostream& out, std::ostream& err,
                   const std::string& lammps_dir = "");

class BenchCommand : public Command {
 public:
  CLI::App* add_to(CLI::App& app, Case& c) override;
  ExitCode run(const Case& c, std::ostream& out, std::ostream& err) override;

 private:
  long steps_ = 2000;
  int repeats_ = 5;
  CLI::App* pair_ = nullptr;
  double seconds_ = 0.3;
  std::string lammps_dir_;
};

}  // namespace bubblebed
