// What `bubblebed run` hangs on the time loop besides the diagnostics,
// the bubbles and the checkpoints: the output instants (series and frames,
// handed to render's output thread, and the live page's state) and a
// progress line.
#pragma once

#include <memory>
#include <ostream>

#include "app/run/live_view.hpp"
#include "app/run/progress.hpp"
#include "app/run/run_snapshot.hpp"
#include "render/run_output.hpp"
#include "solver/config/case.hpp"
#include "solver/run/run_driver.hpp"

namespace bubblebed {

// The series and frames of the output instants, handed to the output thread,
// and with `live` the state of the live page (app/run/live_view.hpp),
// updated by that thread at each frame.
class OutputObserver : public RunObserver {
 public:
  OutputObserver(const Case& c, const Simulation& sim, bool restart, bool live);
  // A run that ends by an exception: the live page says that it failed.
  ~OutputObserver() override;
  OutputObserver(const OutputObserver&) = delete;
  OutputObserver& operator=(const OutputObserver&) = delete;
  void after_step(const Simulation& sim) override;
  // The totals of the output thread, once it has drained (nullptr: no output).
  std::unique_ptr<render::OutputStats> finish();
  // After finish(): the live page's last state, how the run ended (nothing
  // without `live`). Throws FileWriteError when it cannot be written.
  void end_live(const LiveEnding& ending);

 private:
  render::OutputOptions options_;
  OutputPlan plan_;
  std::unique_ptr<render::LiveState> live_;  // outlives output_, whose thread tells it
  bool live_ended_ = false;
  std::unique_ptr<render::RunOutput> output_;
};

// The progress line (progress.hpp): simulated time, speed, ETA, memory.
class ProgressObserver : public RunObserver {
 public:
  ProgressObserver(const Case& c, long end, std::ostream& err);
  void after_step(const Simulation& sim) override;
  // Ends the line before the run's closing report.
  void end() { progress_.end(); }

 private:
  double end_time_, cfd_dt_;
  long end_;
  Progress progress_;
  WarmRate rate_;
};

// What the output thread did, and what the solver waited for it.
void report_output(const render::OutputStats& s, double wall_s, std::ostream& out);

}  // namespace bubblebed
