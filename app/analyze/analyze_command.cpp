#include "app/analyze/analyze_command.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "analysis/analysis_summary.hpp"
#include "analysis/bubble_report.hpp"
#include "analysis/csv_table.hpp"
#include "analysis/experiment.hpp"
#include "analysis/report.hpp"
#include "app/analyze/run_series_file.hpp"
#include "app/case/case_file.hpp"
#include "render/analysis_plots.hpp"
#include "report/run_report.hpp"
#include "solver/config/case_keys.hpp"
#include "solver/laws/minimum_fluidization.hpp"
#include "solver/run/module_parameters.hpp"
#include "solver/util/durable_file.hpp"

namespace bubblebed {

namespace {

namespace fs = std::filesystem;

// What the diagnostics hold: "6001 rows, t = 0 to 6 s, step 0.001 s".
std::string extent_text(const RunSeries& run) {
  std::ostringstream data;
  const auto& t = run.solids_fraction.t_s;
  data << t.size() << " rows";
  if (!t.empty()) data << ", t = " << t.front() << " to " << t.back() << " s, step " << run.step_s
                       << " s";
  return data.str();
}

// The header of the analysis: the keys the key table shows in reports, and
// what the diagnostics hold.
std::vector<std::string> describe(const Case& c, const RunSeries& run) {
  std::ostringstream keys;
  keys << "case:";
  for_each_case_key(c, [&](const CaseKey& k, const auto& value) {
    if (k.reports == InReports::shown) keys << " " << k.name << " = " << value << ";";
  });
  return {keys.str(), "diagnostics: " + extent_text(run)};
}

// A note when the diagnostics stop before the case's end time.
void check_end_time(const Case& c, const RunSeries& run, std::vector<std::string>& notes) {
  if (run.solids_fraction.t_s.empty()) return;
  const double last = run.solids_fraction.t_s.back();
  if (!(last < c.end_time - 1.5 * run.step_s)) return;
  std::ostringstream note;
  note << "the diagnostics end at t = " << last << " s, before end_time = " << c.end_time
       << " s of case.toml";
  notes.push_back(note.str());
}

void write_file(const fs::path& file, const std::string& text) {
  write_file_durably(file.string(), text, "analysis");
}

// The rows of RUN_DIR/bubbles.csv (none without one).
std::vector<BubbleRow> bubble_rows(const fs::path& dir) {
  const fs::path file = dir / "bubbles.csv";
  return fs::exists(file) ? read_bubble_rows(file.string()) : std::vector<BubbleRow>{};
}

// The statistics of the bubbles (present = false without bubbles.csv).
BubbleStatistics analyze_bubbles(const fs::path& dir, const Case& c, const RunSeries& run,
                                 const std::vector<BubbleRow>& rows) {
  // the censuses per window are bubble_interval's (an empty census has no row)
  if (!fs::exists(dir / "bubbles.csv") || run.solids_fraction.t_s.empty() ||
      !(c.bubble_interval > 0.0))
    return {};
  BubbleConditions b;
  // a jet's: the mean over the width, the gas the bed takes in all
  b.inlet_velocity = module_parameters(c).gas.inlet.mean(c.domain_width);
  const bool given = c.minimum_fluidization_velocity > 0.0;
  b.minimum_fluidization = given ? c.minimum_fluidization_velocity
                                 : wen_yu_minimum_fluidization(c.particle_diameter, c.gas_density,
                                                               c.particle_density, c.gas_viscosity,
                                                               c.gravity);
  b.minimum_fluidization_source = given ? "minimum_fluidization_velocity" : "Wen & Yu";
  b.gravity = c.gravity;
  b.min_cells = c.bubble_min_cells;
  b.census_interval_s = c.bubble_interval;
  b.start_s = kSteadyStart;
  b.end_s = run.solids_fraction.t_s.back();
  return bubble_statistics(rows, b);
}

void write_bubble_tables(const fs::path& dir, const BubbleStatistics& b) {
  // an older analysis's bubble files go: the report shows what this one made
  for (const char* old : {"analysis_bubble_sizes.csv", "analysis_bubble_rises.csv",
                          "bubble_sizes.png", "bubble_rise.png"})
    fs::remove(dir / old);
  if (!b.present) return;
  std::ostringstream sizes, rises;
  write_bubble_sizes_csv(b, sizes);
  write_bubble_rises_csv(b, rises);
  write_file(dir / "analysis_bubble_sizes.csv", sizes.str());
  write_file(dir / "analysis_bubble_rises.csv", rises.str());
}

// The experiment's figures compare with the run only in the experiment's
// bed: its width, its uniform inlet, the paper's size and density of
// particles, and either the paper's 4080 discs or the experiment's 39 g as
// 17,562 spheres between its plates 8 mm apart (cases/vanwachem2001_3d.toml).
// A smaller classroom bed, or another scene of cases/, has its own figures
// alone.
bool in_the_experiments_bed(const Case& c) {
  const Case paper;
  constexpr long kExperimentSpheres = 17562;  // 39 g / (1150 kg/m3 (pi/6) (1.545 mm)^3)
  constexpr double kExperimentGap = 0.008;    // m
  const bool count = c.particles == "spheres"
                         ? c.particle_count == kExperimentSpheres && c.plate_gap == kExperimentGap
                         : c.particle_count == paper.particle_count;
  return count && c.domain_width == paper.domain_width &&
         c.inlet_profile == paper.inlet_profile &&
         c.particle_diameter == paper.particle_diameter &&
         c.particle_density == paper.particle_density;
}

}  // namespace

ExitCode analyze_command(const std::string& run_dir, std::ostream& out, std::ostream& err) {
  const fs::path dir(run_dir);
  std::vector<std::string> notes;
  const Case c = read_case_file((dir / "case.toml").string()).c;
  const RunSeries run = read_run_series(dir / "diagnostics.csv", c.probe_height, notes);
  check_end_time(c, run, notes);
  const bool paper_bed = in_the_experiments_bed(c);
  const ExperimentSeries experiment = paper_bed ? embedded_experiment() : ExperimentSeries{};
  RunAnalysis a = analyze_run(run, experiment);
  const std::vector<BubbleRow> bubbles = bubble_rows(dir);
  a.bubbles = analyze_bubbles(dir, c, run, bubbles);
  a.title = run_dir;
  a.description = describe(c, run);
  a.notes.insert(a.notes.begin(), notes.begin(), notes.end());
  const RunExtent extent = run_extent(run, bubbles);
  a.summary = summary_lines(a, run, extent);
  if (!paper_bed)
    a.summary.push_back("  the figures are the run's alone: the bed is not the experiment's (its "
                        "width, or the count or size of its particles, are not the paper's)");
  std::ostringstream markdown, csv, spectra, steady;
  write_markdown(a, markdown);
  write_csv(a, csv);
  write_spectra_csv(a, spectra);
  write_steady_csv(a, steady);
  write_file(dir / "analysis.md", markdown.str());
  write_file(dir / "analysis.csv", csv.str());
  write_file(dir / "analysis_spectra.csv", spectra.str());
  write_file(dir / "analysis_steady.csv", steady.str());
  write_bubble_tables(dir, a.bubbles);
  out << "analyze: " << run_dir << ", " << extent_text(run) << "\n";
  for (const std::string& line : a.summary) out << line << "\n";
  const bool short_run = extent.end_s < windows_end(a);  // the summary says what it lacks
  for (const auto& n : a.notes)
    if (!short_run || n.find("missing (no data in it)") == std::string::npos)
      err << "warning: " << n << "\n";
  std::string plots;
  for (const auto& png : render::write_analysis_plots(run_dir, run, experiment, a))
    plots += (plots.empty() ? "" : ", ") + fs::path(png).filename().string();
  const std::string report = write_run_report(run_dir, c);
  out << "analyze: wrote " << (dir / "analysis.md").string()
      << " (every table), analysis.csv, analysis_steady.csv, analysis_spectra.csv"
      << (plots.empty() ? "" : "; plots: " + plots) << "\n"
      << "Next: open " << report << " in a browser (the figures, the plots, the movie)\n";
  return ExitCode::ok;
}

CLI::App* AnalyzeCommand::add_to(CLI::App& app, Case&) {
  CLI::App* analyze = app.add_subcommand(
      "analyze", "A run's figures against the experiment and the paper, and its report. Range, "
                 "dominant frequency, cycles, bubbles; writes RUN_DIR/analysis.{md,csv}, plots "
                 "and RUN_DIR/report.html");
  analyze->add_option("run_dir", run_dir_, "run directory (of bubblebed run)")->required();
  return analyze;
}

ExitCode AnalyzeCommand::run(const Case&, std::ostream& out, std::ostream& err) {
  return analyze_command(run_dir_, out, err);
}

}  // namespace bubblebed
