#include "app/bench/bench_pair.hpp"

#include <stdlib.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/case/case_options.hpp"
#include "app/jobs/child_runs.hpp"
#include "app/run/pack_command.hpp"
#include "solver/util/number_text.hpp"

namespace bubblebed {

namespace fs = std::filesystem;

namespace {

// A directory of its own under the system's temporary one, removed with it.
struct ScratchDir {
  fs::path path;
  ScratchDir() {
    std::string name = (fs::temp_directory_path() / "bubblebed_bench_pair_XXXXXX").string();
    if (!mkdtemp(name.data())) throw std::runtime_error("cannot make a directory in " + name);
    path = name;
  }
  ~ScratchDir() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
};


// The run of the bench: the case's file, its pack file, output off.
ChildJob run_job(const std::string& program, const fs::path& dir, const std::string& name,
                 const std::string& pack_file, double seconds) {
  return {{program, "run", (dir / "case.toml").string(), "--run_dir", (dir / name).string(),
           "--pack_file", pack_file, "--end_time", shortest_text(seconds),
           "--output_interval", "0", "--frame_interval", "0", "--bubble_interval", "0",
           "--overwrite"},
          (dir / (name + ".log")).string()};
}

// The wall times of the jobs run `at_once` at a time; false when one failed.
bool timed(const std::vector<ChildJob>& jobs, int at_once, std::vector<double>& wall,
           std::ostream& err) {
  bool ok = true;
  wall.assign(jobs.size(), 0.0);
  run_children(jobs, at_once, 3600.0, [&](std::size_t k, const ChildResult& r) {
    wall[k] = r.wall_s;
    if (r.exit_code == 0) return;
    ok = false;
    std::ifstream log(jobs[k].log);
    err << "bench pair: a run failed ("
        << (r.timed_out ? std::string("killed after an hour")
                        : "exit " + std::to_string(r.exit_code) + ", signal " +
                              std::to_string(r.signal))
        << "); its log:\n" << log.rdbuf() << "\n";
  });
  return ok;
}

}  // namespace

ExitCode bench_pair(const Case& c, double seconds, const std::string& program,
                    std::ostream& out, std::ostream& err) {
  if (!fs::exists(c.pack_file)) pack_bed(c, module_parameters(c), out, err);
  const ScratchDir dir;
  std::ofstream(dir.path / "case.toml") << case_file_text(c);
  const std::string pack = fs::absolute(c.pack_file).string();
  out << "bench pair: " << seconds << " s simulated per run from " << c.pack_file
      << ", output off, threads " << (c.threads == 0 ? std::string("0 (all, fitted to the free cores)")
                                                     : std::to_string(c.threads))
      << "\n" << std::flush;
  std::vector<double> alone, pair;
  if (!timed({run_job(program, dir.path, "alone", pack, seconds)}, 1, alone, err))
    return ExitCode::failed;
  out << "  alone:        " << alone[0] << " s wall\n" << std::flush;
  if (!timed({run_job(program, dir.path, "a", pack, seconds),
              run_job(program, dir.path, "b", pack, seconds)},
             2, pair, err))
    return ExitCode::failed;
  char line[200];
  std::snprintf(line, sizeof line,
                "  side by side: %.1f and %.1f s wall, %.2f and %.2f times the run alone "
                "(two cores shared: 2; the collapse: 10 or more)\n",
                pair[0], pair[1], pair[0] / alone[0], pair[1] / alone[0]);
  out << line;
  return ExitCode::ok;
}

}  // namespace bubblebed
