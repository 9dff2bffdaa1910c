// The checkpoints of a run: every `every` steps (checkpoint_interval), at
// the end step and when the run is interrupted, so that --restart can
// continue it bit for bit; never the state of a step a guard stopped.
#pragma once

#include <string>
#include <utility>

#include "solver/run/run_driver.hpp"

namespace bubblebed {

class PeriodicCheckpoint : public RunObserver {
 public:
  PeriodicCheckpoint(std::string path, long every, long end_step)
      : path_(std::move(path)), every_(every), end_step_(end_step) {}
  void after_step(const Simulation& sim) override {
    if (sim.steps() % every_ == 0 || sim.steps() == end_step_) sim.save(path_);
  }
  void at_end(const Simulation& sim, RunEnd end) override {
    if (end == RunEnd::interrupted) sim.save(path_);
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  long every_, end_step_;
};

}  // namespace bubblebed
