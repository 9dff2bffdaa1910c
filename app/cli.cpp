#include "app/cli.hpp"

#include <omp.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/analyze_command.hpp"
#include "app/bench_command.hpp"
#include "app/case_options.hpp"
#include "app/pack_command.hpp"
#include "app/render_command.hpp"
#include "app/run_command.hpp"
#include "app/run_snapshot.hpp"
#include "app/accuracy_ladder.hpp"
#include "app/accuracy_study.hpp"
#include "app/study_command.hpp"
#include "app/stress_map.hpp"
#include "app/sweep_command.hpp"
#include "app/sweep_summary.hpp"
#include "solver/config/case_fields.hpp"
#include "solver/run/packing.hpp"
#include "solver/run/run_advice.hpp"
#include "solver/config/startup_report.hpp"
#include "solver/util/durable_file.hpp"
#include "solver/util/name_table.hpp"

namespace bubblebed {
namespace {

// `bubblebed SUB [options] file.toml [options]` is `bubblebed --case
// file.toml SUB ...`: a word ending in .toml that is not the value of --case
// names the case file.
std::vector<std::string> case_as_option(int argc, const char* const* argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  // `render RUN_DIR`: the run's resolved case is the case file
  if (args.size() >= 2 && args[0] == "render" &&
      std::find(args.begin(), args.end(), "--case") == args.end()) {
    for (std::size_t k = 1; k < args.size(); ++k) {
      if (args[k][0] == '-') { ++k; continue; }  // an option and its value
      const std::string toml = args[k] + "/case.toml";
      if (std::ifstream(toml)) args.insert(args.begin(), {"--case", toml});
      break;
    }
  }
  const auto is_toml = [](const std::string& a) {
    return a.size() > 5 && a.compare(a.size() - 5, 5, ".toml") == 0 && a[0] != '-';
  };
  for (std::size_t k = 0; k < args.size(); ++k) {
    if (!is_toml(args[k]) || (k > 0 && args[k - 1] == "--case")) continue;
    const std::string file = args[k];
    args.erase(args.begin() + static_cast<long>(k));
    args.insert(args.begin(), {"--case", file});
    break;
  }
  return args;
}

}  // namespace

int run_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  Case c;
  CLI::App app{"bubblebed: CFD-DEM of a bubbling fluidized bed with the decoupled "
               "interaction model"};
  app.set_config("--case", "", "TOML case file (default: the built-in van Wachem 2001 case; "
                 "`bubblebed case` prints it)");
  app.allow_config_extras(CLI::config_extras_mode::error);
  app.require_subcommand(1);
  add_case_options(app, c);

  auto* pack = app.add_subcommand("pack", "insert and settle the bed, write pack_file");
  add_case_options(*pack, c);
  pack->fallthrough();  // --case after the subcommand
  auto* run = app.add_subcommand(
      "run", "fluidize the packed bed (packing first if pack_file is absent) to end_time; "
             "writes run_dir/{case.toml, diagnostics.csv, checkpoint.bbck, summary.txt}");
  add_case_options(*run, c);
  run->fallthrough();
  bool run_restart = false, run_overwrite = false;
  run->add_flag("--restart", run_restart,
                "continue the run in run_dir from its checkpoint, with the case it was made with: "
                "only end_time, threads, checkpoint_interval, run_dir and pack_file may differ "
                "(any other difference is refused, naming the keys)");
  bool run_accept_changes = false;
  run->add_flag("--accept_changes", run_accept_changes,
                "with --restart: let any key differ from the run's case; each difference is "
                "listed and takes effect (the run becomes another run from that time on)");
  run->add_flag("--overwrite", run_overwrite, "replace a run already in run_dir");
  bool run_resume = false;
  run->add_flag("--resume", run_resume,
                "continue the run in run_dir from its checkpoint if there is one (a run that a "
                "guard stopped is not run again: its message is said, exit 3), else start it "
                "(for sweeps and job lists, which can then be re-run)");
  auto* analyze = app.add_subcommand(
      "analyze", "signals of a run against the experiment and the paper: range, dominant "
                 "frequency, cycles; writes RUN_DIR/analysis.{md,csv}");
  std::string analyze_dir;
  analyze->add_option("run_dir", analyze_dir, "run directory (of bubblebed run)")->required();
  auto* render_cmd = app.add_subcommand(
      "render", "frames and animations from the saved series of a run (no re-simulation), "
                "with the frame_* options of RUN_DIR/case.toml unless given here");
  std::string render_dir;
  render_cmd->add_option("run_dir", render_dir, "run directory (of bubblebed run)")->required();
  add_case_options(*render_cmd, c);
  render_cmd->fallthrough();
  auto* bench = app.add_subcommand("bench", "benchmarks that print figures");
  bench->require_subcommand(1);
  auto* bench_dem = bench->add_subcommand("dem", "ns per particle-step of the settled bed");
  add_case_options(*bench_dem, c);
  bench_dem->fallthrough();
  bench->fallthrough();
  long bench_steps = 2000;
  int bench_repeats = 5;
  bench_dem->add_option("--steps", bench_steps, "DEM steps per timed run")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  bench_dem->add_option("--repeats", bench_repeats, "timed runs per thread count")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  auto* study = app.add_subcommand("study", "studies that run a case and print figures");
  study->require_subcommand(1);
  study->fallthrough();
  auto* study_fluidization = study->add_subcommand(
      "fluidization", "the fluidization curve: the pressure drop over the bed with the inlet "
                      "velocity stepped up, against the bed's buoyant weight");
  add_case_options(*study_fluidization, c);
  study_fluidization->fallthrough();
  std::string fluidization_steps;
  study_fluidization->add_option(
      "--steps", fluidization_steps,
      "U:settle:average,... [m/s, s, s] (default: 0.2, 0.4, 0.5 m/s settled and averaged 0.05 s "
      "each; 0.6, 0.7, 0.8, 1.0, 1.2 m/s settled 0.2 s, averaged 0.8 s)");
  auto* study_accuracy = study->add_subcommand(
      "accuracy", "run time against error: the ladder of settings (cfd_dt, dem_dt, grid, "
                  "kernel-sum interval, SIMPLER tolerance, convection, presets) from one state "
                  "over short horizons, and optionally long runs against a reference's seed "
                  "scatter; tables, CSV and Pareto plots in --study_dir");
  add_case_options(*study_accuracy, c);
  study_accuracy->fallthrough();
  AccuracyStudyOptions accuracy;
  study_accuracy->add_option("--study_dir", accuracy.study_dir, "output directory [path]")
      ->capture_default_str();
  study_accuracy->add_option("--start", accuracy.start,
                             "checkpoint of a run of this case to start the short horizons "
                             "from (default: STUDY_DIR/start.bbck, made from the packed bed)");
  study_accuracy->add_option("--spin_up", accuracy.spin_up_s,
                             "simulated time from the packed bed to the made start state [s]")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  study_accuracy->add_option("--horizons", accuracy.horizons,
                             "comma-separated times after the start state at which the short-"
                             "horizon errors are measured [s]")
      ->capture_default_str();
  study_accuracy->add_option("--rows", accuracy.rows,
                             "short-horizon rows, comma-separated, all, or \"\" for none: " +
                                 names_of(kStudyRows))
      ->capture_default_str();
  study_accuracy->add_option("--statistics", accuracy.statistics,
                             "rows of the long runs, comma-separated (default none; the "
                             "reference is added)");
  study_accuracy->add_option("--duration", accuracy.duration_s,
                             "simulated time of each long run [s], > 2 (the steady part starts "
                             "at 2 s)")
      ->capture_default_str()
      ->check(CLI::Range(2.5, 1e4));
  study_accuracy->add_option("--seeds", accuracy.seeds, "pack seeds of the long runs")
      ->capture_default_str();
  study_accuracy->add_option("--reference", accuracy.reference,
                             "the row the long runs are compared with")
      ->capture_default_str();
  StressOptions stress_options;
  CLI::App* stress = add_stress_subcommand(app, c, stress_options);
  SweepOptions sweep_options;
  CLI::App* sweep = add_sweep_subcommand(app, c, sweep_options);
  auto* summarize = app.add_subcommand(
      "summarize", "one table of every run of a sweep (SWEEP_DIR/summary.csv and .md: how each "
                   "ended, frequencies, bed height, pressure drop, bubbles, momentum imbalance) "
                   "and plots against the swept keys (summary_*.png)");
  std::string summarize_dir;
  summarize->add_option("sweep_dir", summarize_dir, "sweep directory (of bubblebed sweep)")
      ->required();
  auto* show_case = app.add_subcommand(
      "case", "print the built-in default case file (TOML), or with --resolved the case "
              "resolved from a case file and options, every parameter included");
  bool resolved = false;
  show_case->add_flag("--resolved", resolved, "print the resolved case");
  bool check = false;
  show_case->add_flag("--check", check,
                      "check the case and print the pre-run advisor (contact time against "
                      "dem_dt, the overlap of the impacts U implies against the overlap guard, "
                      "the cell size in d_p, the gas CFL number) without running");
  add_case_options(*show_case, c);
  show_case->fallthrough();

  std::vector<std::string> args = case_as_option(argc, argv);
  std::reverse(args.begin(), args.end());  // CLI11 takes them reversed
  try {
    app.parse(args);
  } catch (const CLI::ConfigError& e) {
    err << "error: " << describe_parse_error(e, app.get_config_ptr()->as<std::string>()) << "\n";
    return 2;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() != 0) err << "error: ";
    return app.exit(e, out, err) == 0 ? 0 : 2;
  }
  if (analyze->parsed()) return analyze_command(analyze_dir, out, err);
  if (summarize->parsed()) return summarize_command(summarize_dir, out, err);
  if (show_case->parsed() && !resolved && !check) {
    out << default_case_toml();
    return 0;
  }
  try {
    c.validate();
    output_options(c);  // render's names: output_fields, frame_scenes, frame_colour
  } catch (const CaseError& e) {
    err << "error: " << e.what() << "\n";
    return 2;
  } catch (const UnknownNameError& e) {
    err << "error: " << e.what() << "\n";
    return 2;
  }
  if (show_case->parsed() && check) {
    const Derived d = derive(c);
    report_derived(c, d, out);
    report_grid(c, out);
    report_advice(advise(c, d), out);
    return 0;
  }
  if (show_case->parsed()) {
    out << to_toml(c);
    return 0;
  }
  if (c.threads > 0) omp_set_num_threads(c.threads);
  try {
    if (pack->parsed()) return pack_command(c, module_parameters(c), out, err);
    if (render_cmd->parsed()) return render_command(c, render_dir, out, err);
    if (run->parsed()) {
      if (run_restart && run_overwrite) {
        err << "error: --restart and --overwrite exclude each other\n";
        return 2;
      }
      if (run_accept_changes && !run_restart) {
        err << "error: --accept_changes goes with --restart\n";
        return 2;
      }
      if (run_resume && (run_restart || run_overwrite)) {
        err << "error: --resume excludes --restart and --overwrite\n";
        return 2;
      }
      return run_command(c, run_resume           ? RunStart::Resume
                            : run_accept_changes ? RunStart::RestartWithChanges
                            : run_restart      ? RunStart::Restart
                            : run_overwrite    ? RunStart::Overwrite
                                               : RunStart::Fresh,
                         out, err);
    }
    if (bench_dem->parsed()) return bench_dem_command(c, bench_steps, bench_repeats, out, err);
    if (study_fluidization->parsed())
      return study_fluidization_command(c, fluidization_steps, out, err);
    if (study_accuracy->parsed()) return study_accuracy_command(c, accuracy, out, err);
    if (stress->parsed()) return stress_command(c, stress_options, out, err);
    if (sweep->parsed()) return sweep_command(c, sweep_options, out, err);
  } catch (const CaseError& e) {
    err << "error: " << e.what() << "\n";
    return 2;
  } catch (const PackingError& e) {
    err << "error: " << e.what() << "\n";
    return 2;
  } catch (const FileWriteError& e) {
    err << "error: " << e.what() << "\n";
    return 4;
  } catch (const std::exception& e) {
    err << "error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}

}  // namespace bubblebed
