// The thread governor (run/thread_governor.hpp): the rule that fits the
// threads to the free cores, the CPU accounting it reads from the kernel
// (the busy time of the cores it may run on holds this process's own),
// the counts it keeps, and a governor that gives a core up to a process
// spinning beside it.
#include <gtest/gtest.h>

#include <omp.h>
#include <sched.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <vector>

#include "solver/run/thread_governor.hpp"
#include "solver/util/stopwatch.hpp"

using namespace bubblebed;

namespace {

// Busy on this thread for `seconds` of wall time.
void spin(double seconds) {
  const Stopwatch clock;
  volatile double x = 0.0;
  while (clock.seconds() < seconds) x = x + 1.0;
}

}  // namespace

TEST(ThreadGovernor, FitsTheThreadsToTheFreeCoresWithAMargin) {
  // two cores, two threads: the other processes' use from none to all
  EXPECT_EQ(fitting_threads(0.0, 2, 2, 2), 2);
  EXPECT_EQ(fitting_threads(0.3, 2, 2, 2), 2);   // 1.7 free: within the margin
  EXPECT_EQ(fitting_threads(0.5, 2, 2, 2), 1);   // 1.5 free: one core given up
  EXPECT_EQ(fitting_threads(1.0, 2, 2, 2), 1);   // a second run of one core
  EXPECT_EQ(fitting_threads(2.0, 2, 2, 2), 1);   // never fewer than one
  // one thread: back to two only when nearly two cores are free
  EXPECT_EQ(fitting_threads(0.4, 2, 1, 2), 1);
  EXPECT_EQ(fitting_threads(0.2, 2, 1, 2), 2);
  // never more than the most asked for, nor more than the cores free
  EXPECT_EQ(fitting_threads(0.0, 8, 2, 2), 2);
  EXPECT_EQ(fitting_threads(0.0, 8, 4, 8), 8);
  EXPECT_EQ(fitting_threads(5.0, 8, 8, 8), 3);
}

TEST(ThreadGovernor, TheCoresBusyTimeHoldsThisProcesssOwn) {
  const std::vector<int> cores = allowed_cores();
  ASSERT_FALSE(cores.empty());
  EXPECT_EQ(static_cast<int>(cores.size()), omp_get_num_procs()) << "the affinity OpenMP sees";
  const CpuTimes before = read_cpu_times(cores);
  ASSERT_TRUE(before.valid()) << "/proc/stat unreadable";
  spin(0.3);
  const CpuTimes after = read_cpu_times(cores);
  const double own = after.own - before.own, busy = after.cores_busy - before.cores_busy;
  EXPECT_NEAR(own, 0.3, 0.1) << "0.3 s of wall time busy on one thread";
  // the kernel counts the cores in clock ticks (10 ms): ours is in it
  EXPECT_GE(busy, own - 0.05);
  // a core this process may not run on is not read
  EXPECT_FALSE(read_cpu_times({CPU_SETSIZE - 1}).valid());
}

// A count given by the case or by OMP_NUM_THREADS is kept: the governor
// is off (it may set at most one thread, and is not enabled).
TEST(ThreadGovernor, ACountGivenByTheCaseOrTheEnvironmentIsKept) {
  EXPECT_EQ(governed_threads(2), 1);
  EXPECT_EQ(governed_threads(1), 1);
  const char* env = std::getenv("OMP_NUM_THREADS");
  const std::string saved = env ? env : "";
  setenv("OMP_NUM_THREADS", "2", 1);
  EXPECT_EQ(governed_threads(0), 1);
  unsetenv("OMP_NUM_THREADS");
  EXPECT_EQ(governed_threads(0), omp_get_max_threads());
  if (env) setenv("OMP_NUM_THREADS", saved.c_str(), 1);
}

TEST(ThreadGovernor, GivesACoreUpToAProcessSpinningBesideIt) {
  if (omp_get_num_procs() != 2) GTEST_SKIP() << "the rule is checked for two cores";
  omp_set_num_threads(2);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {  // another process using one core
    spin(3.0);
    _exit(0);
  }
  {
    ThreadGovernor governor(2, 0.5);
    const Stopwatch clock;
    while (clock.seconds() < 1.6) {
      governor.poll();
      spin(0.01);  // this process busy too, as a run is
    }
    EXPECT_EQ(governor.threads(), 1) << "others used " << governor.last_others() << " cores";
    EXPECT_EQ(omp_get_max_threads(), 1);
  }
  EXPECT_EQ(omp_get_max_threads(), 2) << "the threads it started with are set again";
  kill(child, SIGKILL);
  waitpid(child, nullptr, 0);
  omp_set_num_threads(omp_get_num_procs());
}
