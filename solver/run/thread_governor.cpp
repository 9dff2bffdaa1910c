#include "solver/run/thread_governor.hpp"

#include <omp.h>
#include <sched.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace bubblebed {

int fitting_threads(double others, int cores, int threads, int max_threads) {
  const double free = cores - std::max(others, 0.0);
  int fit = threads;
  if (free < threads - 0.4) fit = static_cast<int>(std::floor(free + 0.4));
  if (free > threads + 0.75) fit = static_cast<int>(std::floor(free + 0.25));
  return std::clamp(fit, 1, std::max(max_threads, 1));
}

int governed_threads(int case_threads) {
  if (case_threads > 0 || std::getenv("OMP_NUM_THREADS")) return 1;
  return omp_get_max_threads();
}

std::vector<int> allowed_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  std::vector<int> cores;
  if (sched_getaffinity(0, sizeof set, &set) != 0) return cores;
  for (int k = 0; k < CPU_SETSIZE; ++k)
    if (CPU_ISSET(k, &set)) cores.push_back(k);
  return cores;
}

CpuTimes read_cpu_times(const std::vector<int>& cores) {
  CpuTimes t;
  // "cpuN user nice system idle iowait irq softirq steal ..." in clock ticks
  std::ifstream stat("/proc/stat");
  double busy = 0.0;
  std::size_t found = 0;
  for (std::string line; std::getline(stat, line);) {
    if (line.rfind("cpu", 0) != 0 || line.size() < 4 || line[3] < '0' || line[3] > '9') continue;
    std::istringstream words(line.substr(3));
    int core;
    double user, nice, system, idle, iowait, irq, softirq;
    if (!(words >> core >> user >> nice >> system >> idle >> iowait >> irq >> softirq)) continue;
    if (!std::binary_search(cores.begin(), cores.end(), core)) continue;
    busy += user + nice + system + irq + softirq;
    ++found;
  }
  if (!cores.empty() && found == cores.size()) t.cores_busy = busy / sysconf(_SC_CLK_TCK);
  rusage r{};
  if (getrusage(RUSAGE_SELF, &r) == 0)
    t.own = r.ru_utime.tv_sec + 1e-6 * r.ru_utime.tv_usec + r.ru_stime.tv_sec +
            1e-6 * r.ru_stime.tv_usec;
  return t;
}

ThreadGovernor::ThreadGovernor(int max_threads, double interval_s)
    : max_threads_(std::max(max_threads, 1)),
      threads_(std::min(omp_get_max_threads(), max_threads_)),
      start_threads_(omp_get_max_threads()),
      cores_(allowed_cores()),
      interval_s_(interval_s),
      last_(read_cpu_times(cores_)) {
  enabled_ = max_threads_ > 1 && last_.valid();
}

ThreadGovernor::~ThreadGovernor() {
  if (changes_ > 0) omp_set_num_threads(start_threads_);
}

void ThreadGovernor::poll() {
  const double t = clock_.seconds();
  if (!enabled_ || t - last_look_s_ < interval_s_) return;
  last_look_s_ = t;
  const CpuTimes now = read_cpu_times(cores_);
  if (!now.valid()) return;  // a sample missed: the next look spans both intervals
  others_ = ((now.cores_busy - last_.cores_busy) - (now.own - last_.own)) / (t - last_good_s_);
  last_ = now;
  last_good_s_ = t;
  const int fit =
      fitting_threads(others_, static_cast<int>(cores_.size()), threads_, max_threads_);
  if (fit == threads_) return;
  threads_ = fit;
  ++changes_;
  omp_set_num_threads(threads_);
}

}  // namespace bubblebed
