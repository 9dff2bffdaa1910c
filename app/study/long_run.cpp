#include "app/study/long_run.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <utility>

#include "analysis/text_format.hpp"
#include "app/analyze/run_statistics_files.hpp"
#include "app/case/case_options.hpp"
#include "app/command/number_list.hpp"
#include "app/run/restart_case.hpp"
#include "app/run/run_command.hpp"
#include "solver/run/checkpoint.hpp"
#include "solver/config/case_keys.hpp"

namespace bubblebed {
namespace {

namespace fs = std::filesystem;

// Whether the row's bed differs from the study case's: a key that changes
// the packing (particle_count, ...) set otherwise.
bool packs_its_own(const Case& base, const Case& row) {
  for (const CaseKey& k : case_keys())
    if (k.packing == Packing::changes && k.name != std::string("pack_seed") &&
        key_value_text(k, base) != key_value_text(k, row))
      return true;
  return false;
}

// Whether the run in `run` is finished (its checkpoint at c's end_time) and
// differs from c at most in what it wrote beside its results: its series and
// frames (the output and frames sections observe the run and change none of
// its diagnostics) and the keys a restart may change. Such a run is kept as
// it is; any other difference goes to the restart, which names it.
bool finished_alike(const fs::path& run, const Case& c) {
  const fs::path checkpoint = run / "checkpoint.bbck";
  if (!fs::exists(checkpoint) || !fs::exists(run / "diagnostics.csv")) return false;
  const CheckpointInfo info = read_checkpoint_info(checkpoint.string());
  if (info.header.time < c.end_time - 0.5 * c.cfd_dt) return false;
  for (const RestartDifference& d : restart_differences(info.case_toml, c)) {
    const Section s = case_key(d.key).section;
    if (!d.takes_effect && s != Section::output && s != Section::frames) return false;
  }
  return true;
}

}  // namespace

Case case_with_options(const Case& base, const std::string& options, const std::string& where) {
  Case c = base;
  std::vector<std::pair<std::string, std::string>> values;
  std::stringstream words(options);
  for (std::string key, value; words >> key >> value;) values.emplace_back(key.substr(2), value);
  apply_case_options(c, values, where);
  c.validate();
  return c;
}

fs::path long_run_dir(const std::string& study_dir, const std::string& name, int seed) {
  return fs::path(study_dir) / "runs" / (name + "_s" + std::to_string(seed));
}

ExitCode ensure_long_run(const Case& base, const Case& row, const std::string& name, int seed,
                         const std::string& study_dir, double duration_s, std::ostream& out,
                         std::ostream& err) {
  Case c = row;
  const fs::path run = long_run_dir(study_dir, name, seed);
  const std::string packing = packs_its_own(base, row) ? "packed_" + name + "_s" : "packed_s";
  c.run_dir = run.string();
  c.end_time = duration_s;
  c.pack_seed = static_cast<std::uint64_t>(seed);
  c.pack_file = (fs::path(study_dir) / (packing + std::to_string(seed) + ".bbck")).string();
  c.output_interval = 0.05;
  c.output_fields = "solids_fraction";
  c.frame_interval = 0.0;
  c.validate();
  if (finished_alike(run, c)) {
    out << "study: " << run.string() << " (finished)" << std::endl;
    return ExitCode::ok;
  }
  const bool resume = fs::exists(run / "checkpoint.bbck");
  out << "study: " << run.string() << (resume ? " (resumed or finished)" : "") << std::endl;
  return run_command(c,
                     resume                                ? RunStart::Restart
                     : fs::exists(run / "diagnostics.csv") ? RunStart::Overwrite
                                                           : RunStart::Fresh,
                     out, err);
}

SeedRuns run_seeds(const Case& base, const Case& row, const std::string& name,
                   const std::vector<int>& seeds, const std::string& study_dir, double duration_s,
                   std::ostream& out, std::ostream& err) {
  SeedRuns r;
  for (int seed : seeds) {
    const ExitCode code = guarded(err, [&] {
      return ensure_long_run(base, row, name, seed, study_dir, duration_s, out, err);
    });
    const fs::path run = long_run_dir(study_dir, name, seed);
    if (code == ExitCode::interrupted) {
      r.code = code;
      return r;
    }
    if (code != ExitCode::ok) {
      err << "study: " << run.string() << " did not finish (exit " << exit_status(code)
          << "); its statistics are left out\n";
      if (r.code == ExitCode::ok) r.code = code;
      continue;
    }
    r.statistics.push_back(read_run_statistics(run.string(), base.probe_height));
    r.wall_per_s += run_wall_per_s(run) / static_cast<double>(seeds.size());
  }
  return r;
}

double run_wall_per_s(const fs::path& run) {
  std::ifstream f(run / "summary.txt");
  double per_s = NAN;
  for (std::string line; std::getline(f, line);) {
    const auto k = line.find("s wall: ");
    if (k != std::string::npos) per_s = std::atof(line.c_str() + k + 8);
  }
  return per_s;
}

std::vector<int> parse_seeds(const std::string& list) {
  std::vector<int> seeds;
  for (double s : parse_numbers("--seeds", list)) {
    if (s != std::floor(s) || s > 2e9)
      throw BadInput("--seeds: " + format("%g", s) + " is not a positive integer");
    seeds.push_back(static_cast<int>(s));
  }
  return seeds;
}

}  // namespace bubblebed
