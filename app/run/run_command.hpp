// `bubblebed run`: fluidize the packed bed of a case and measure it.
#pragma once

#include <ostream>

#include "app/command/command.hpp"
#include "solver/config/case.hpp"

namespace bubblebed {

// Restart continues with the case the run was made with (only the keys the
// key table lets a restart change may differ); RestartWithChanges lets
// every key differ, each listed as taking effect (--restart
// --accept_changes). Resume (sweeps, job lists): continue the run in
// run_dir from its checkpoint; a run that a guard stopped is not run again
// (its message is said again, exit 3); with no checkpoint, start it afresh
// (Overwrite).
enum class RunStart { Fresh, Overwrite, Restart, RestartWithChanges, Resume };

// RUN_DIR/stopped.txt: the guard's message of a run that a guard stopped
// (removed when the run starts again).
constexpr const char* kStoppedFile = "stopped.txt";

// Runs c to c.end_time in c.run_dir (case.toml, diagnostics.csv,
// checkpoint.bbck, summary.txt, and the series, frames and movies the case
// asks for; with `live`, live.html and live_state.js). Returns ok,
// bad_input (live with no frames among the reasons), failed (a stability
// guard stopped the run), output_failed or interrupted (state saved).
ExitCode run_command(const Case& c, RunStart start, std::ostream& out, std::ostream& err,
                     bool live = false);

class RunCommand : public Command {
 public:
  CLI::App* add_to(CLI::App& app, Case& c) override;
  ExitCode run(const Case& c, std::ostream& out, std::ostream& err) override;

 private:
  bool restart_ = false, accept_changes_ = false, overwrite_ = false, resume_ = false,
       live_ = false;
};

}  // namespace bubblebed
