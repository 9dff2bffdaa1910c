// The solver's threads fitted to the cores the rest of the machine leaves
// free. Two runs of two threads each on two cores collapse: each one's
// OpenMP threads spin at barriers while the thread they wait for is
// descheduled, and both run 10-20 times slower instead of twice
// (docs/performance.md, "Two runs at once"). The results do not depend on
// the thread count, so it may change between any two steps: about once a
// second of wall time the governor measures the CPU that other processes
// used on the cores this process may run on (their busy time in
// /proc/stat less this process's own, getrusage) and sets the threads to
// the cores they leave free, at least one. A change of the count lets
// libgomp allocate its new team once.
#pragma once

#include <vector>

#include "solver/run/run_driver.hpp"
#include "solver/util/stopwatch.hpp"

namespace bubblebed {

// The threads for the cores `others` [cores] used of `cores`, running with
// `threads`, at most `max_threads`: fewer when the free cores fall 0.4
// below the threads, more when they exceed them by 0.75 (a margin either
// way, so that the noise of a second's sample does not flip it).
int fitting_threads(double others, int cores, int threads, int max_threads);

// The most threads a governor of a case's `threads` may set: 1 (it is
// off) when the case gives a count or the environment does
// (OMP_NUM_THREADS), else the cores.
int governed_threads(int case_threads);

// CPU time [s]: the busy time (idle, waiting for I/O and a hypervisor's
// steal excluded) of the cores this process may run on, and this
// process's own; negative when unreadable.
struct CpuTimes {
  double cores_busy = -1.0;
  double own = -1.0;
  bool valid() const { return cores_busy >= 0.0 && own >= 0.0; }
};
CpuTimes read_cpu_times(const std::vector<int>& cores);
// The cores this process may run on (its affinity), by number.
std::vector<int> allowed_cores();

class ThreadGovernor : public RunObserver {
 public:
  // max_threads: the most it sets (governed_threads); a look every
  // interval_s of wall time.
  explicit ThreadGovernor(int max_threads, double interval_s = 1.0);
  // The threads it started with are set again.
  ~ThreadGovernor() override;
  ThreadGovernor(const ThreadGovernor&) = delete;
  ThreadGovernor& operator=(const ThreadGovernor&) = delete;

  void after_step(const Simulation&) override { poll(); }
  // A look if interval_s has passed since the last (a clock read otherwise).
  void poll();
  int threads() const { return threads_; }
  int changes() const { return changes_; }
  double last_others() const { return others_; }  // cores, at the last look

 private:
  int max_threads_, threads_, start_threads_;
  std::vector<int> cores_;
  double interval_s_;
  bool enabled_;
  Stopwatch clock_;
  double last_look_s_ = 0.0, last_good_s_ = 0.0;  // clock_ at the last look, the last good sample
  CpuTimes last_;
  double others_ = 0.0;
  int changes_ = 0;
};

}  // namespace bubblebed
