#include "app/run/run_observers.hpp"

#include <cmath>
#include <cstdio>

#include "app/run/resident_memory.hpp"

namespace bubblebed {

OutputObserver::OutputObserver(const Case& c, const Simulation& sim, bool restart, bool live)
    : options_(output_options(c)), plan_(output_plan(c)) {
  if (live) live_ = std::make_unique<render::LiveState>(live_setup(c));
  if (plan_.series_every > 0 || plan_.frame_every > 0)
    output_ = std::make_unique<render::RunOutput>(c.run_dir, options_, c.domain_width,
                                                  c.domain_height, restart, sim.time(),
                                                  live_.get());
}

OutputObserver::~OutputObserver() {
  if (!live_ || live_ended_) return;
  try {
    output_.reset();  // its thread has stopped telling the live state
    end_live({render::LiveEnd::failed, "The run stopped with an error: see what it printed."});
  } catch (...) {
  }
}

void OutputObserver::after_step(const Simulation& sim) {
  const long k = sim.steps();
  const bool series = plan_.series_at(k), frame = plan_.frame_at(k);
  if (output_ && (series || frame))
    output_->submit(take_snapshot(sim, options_, series, frame, frame ? k / plan_.frame_every : 0));
}

std::unique_ptr<render::OutputStats> OutputObserver::finish() {
  if (!output_) return nullptr;
  return std::make_unique<render::OutputStats>(output_->finish());
}

void OutputObserver::end_live(const LiveEnding& ending) {
  if (!live_) return;
  live_ended_ = true;
  live_->ended(ending.end, ending.message);
}

ProgressObserver::ProgressObserver(const Case& c, long end, std::ostream& err)
    : end_time_(c.end_time), cfd_dt_(c.cfd_dt), end_(end), progress_(err) {}

void ProgressObserver::after_step(const Simulation& sim) {
  if (!progress_.due()) return;
  const double rate = rate_.update(progress_, static_cast<double>(sim.steps()));  // steps/s
  char line[200];
  if (std::isnan(rate))
    std::snprintf(line, sizeof line, "run: t = %.3f / %.3f s  (measuring the speed)  %.0f MiB",
                  sim.time(), end_time_, resident_mib());
  else
    std::snprintf(line, sizeof line,
                  "run: t = %.3f / %.3f s  %.0f steps/s  %.1f s wall per simulated s  ETA %.0f s  "
                  "%.0f MiB",
                  sim.time(), end_time_, rate, 1.0 / (rate * cfd_dt_), (end_ - sim.steps()) / rate,
                  resident_mib());
  progress_.print(line);
}

void report_output(const render::OutputStats& s, double wall, std::ostream& out) {
  char line[400];
  if (s.series_written > 0) {
    std::snprintf(line, sizeof line,
                  "output: %ld series instants (particles.pvd, fields.pvd), %.1f ms each\n",
                  s.series_written, s.series_ms / s.series_written);
    out << line;
  }
  if (s.frames_written > 0) {
    const double n = static_cast<double>(s.frames_written);
    std::snprintf(line, sizeof line,
                  "output: %ld frames, %.1f ms each (render %.1f, read-back %.1f, PNG %.1f) on the "
                  "output thread\n",
                  s.frames_written, s.frame_ms.total_ms() / n, s.frame_ms.render_ms / n,
                  s.frame_ms.readback_ms / n, s.frame_ms.encode_ms / n);
    out << line;
  }
  std::snprintf(line, sizeof line,
                "output: the solver waited %.2f s for the output thread (%.1f%% of %.1f s)\n",
                1e-3 * s.solver_wait_ms, 0.1 * s.solver_wait_ms / wall, wall);
  out << line;
  for (const auto& m : s.movies) out << "output: wrote " << m << "\n";
  for (const auto& n : s.notes) out << "output: " << n << "\n";
}

}  // namespace bubblebed
