#include "app/analyze_command.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "analysis/csv_table.hpp"
#include "analysis/experiment.hpp"
#include "analysis/report.hpp"
#include "app/case_file.hpp"
#include "render/analysis_plots.hpp"
#include "solver/config/case_fields.hpp"
#include "solver/run/diagnostics.hpp"

namespace bubblebed {

namespace {

namespace fs = std::filesystem;

// Case keys shown in the header of the analysis.
const char* const kShownCaseKeys[] = {"coupling", "inlet_velocity", "end_time", "cfd_dt",
                                      "particle_count"};

const std::vector<double>& require_column(const CsvTable& table, const std::string& name,
                                          const fs::path& file) {
  const std::vector<double>* column = table.find(name);
  if (!column) throw AnalysisError(file.string() + ": no column '" + name + "' in the header");
  return *column;
}

double median_step(const std::vector<double>& t) {
  if (t.size() < 2) return 1e-3;
  std::vector<double> steps;
  for (std::size_t i = 1; i < t.size(); ++i) steps.push_back(t[i] - t[i - 1]);
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  return steps[steps.size() / 2];
}

// The run's series from diagnostics.csv. Rows from the first non-finite
// value in a used column on are dropped (with a note): a diverged run.
RunSeries read_run_series(const fs::path& file, double probe_height,
                          std::vector<std::string>& notes) {
  std::ifstream in(file);
  if (!in) throw AnalysisError("cannot open " + file.string());
  const CsvTable table = read_csv(in, file.string());
  const auto name_of = [&](const char* key) { return diagnostics_column_name(key, probe_height); };
  const std::vector<double>& t = require_column(table, name_of("time"), file);
  const std::pair<const char*, bool> used[] = {
      {"solids_fraction_probe", true}, {"pressure_probe", true},     {"bed_height_p99", true},
      {"bed_height_top", false},       {"bed_height_profile", false}, {"bubble_chord_probe", false},
      {"flux_emulsion", false},        {"flux_intermediate", false},  {"flux_bubble", false},
      {"circulation", false}};
  std::vector<const std::vector<double>*> columns;
  for (const auto& [key, required] : used) {
    const std::string name = name_of(key);
    columns.push_back(required ? &require_column(table, name, file) : table.find(name));
    if (!columns.back()) notes.push_back(file.string() + ": no column " + name + "; not analysed");
  }
  std::size_t rows = t.size();
  for (std::size_t i = 0; i < rows; ++i) {
    bool finite = std::isfinite(t[i]);
    for (const auto* c : columns) finite = finite && (!c || std::isfinite((*c)[i]));
    if (finite) continue;
    notes.push_back(file.string() + ": a non-finite value in data row " + std::to_string(i + 1) +
                    "; only the rows before it are analysed");
    rows = i;
  }
  for (std::size_t i = 1; i < rows; ++i)
    if (!(t[i] > t[i - 1]))
      throw AnalysisError(file.string() + ": t_s is not increasing at data row " +
                          std::to_string(i + 1));
  auto series = [&](const std::vector<double>* column) {
    Series s;
    if (!column) return s;
    s.t_s.assign(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(rows));
    s.value.assign(column->begin(), column->begin() + static_cast<std::ptrdiff_t>(rows));
    return s;
  };
  RunSeries run;
  run.probe_height = probe_height;
  run.solids_fraction = series(columns[0]);
  run.pressure = series(columns[1]);
  run.bed_height_p99 = series(columns[2]);
  run.bed_height_top = series(columns[3]);
  run.bed_height_profile = series(columns[4]);
  run.bubble_chord = series(columns[5]);
  run.flux_emulsion = series(columns[6]);
  run.flux_intermediate = series(columns[7]);
  run.flux_bubble = series(columns[8]);
  run.circulation = series(columns[9]);
  run.step_s = median_step(run.solids_fraction.t_s);
  return run;
}

std::vector<std::string> describe(const Case& c, const RunSeries& run) {
  std::ostringstream keys;
  keys << "case:";
  for_each_case_field(c, [&](const char* name, const auto& value, const auto&) {
    for (const char* key : kShownCaseKeys)
      if (std::string(key) == name) keys << " " << key << " = " << value << ";";
  });
  std::ostringstream data;
  const auto& t = run.solids_fraction.t_s;
  data << "diagnostics: " << t.size() << " rows";
  if (!t.empty()) data << ", t = " << t.front() << " to " << t.back() << " s, step " << run.step_s
                       << " s";
  return {keys.str(), data.str()};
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
  std::ofstream out(file);
  out << text;
  if (!out) throw AnalysisError("cannot write " + file.string());
}

}  // namespace

int analyze_command(const std::string& run_dir, std::ostream& out, std::ostream& err) {
  try {
    const fs::path dir(run_dir);
    std::vector<std::string> notes;
    const Case c = read_case_file((dir / "case.toml").string());
    const RunSeries run = read_run_series(dir / "diagnostics.csv", c.probe_height, notes);
    check_end_time(c, run, notes);
    RunAnalysis a = analyze_run(run, embedded_experiment());
    a.title = run_dir;
    a.description = describe(c, run);
    a.notes.insert(a.notes.begin(), notes.begin(), notes.end());
    std::ostringstream markdown, csv, spectra, steady;
    write_markdown(a, markdown);
    write_csv(a, csv);
    write_spectra_csv(a, spectra);
    write_steady_csv(a, steady);
    write_file(dir / "analysis.md", markdown.str());
    write_file(dir / "analysis.csv", csv.str());
    write_file(dir / "analysis_spectra.csv", spectra.str());
    write_file(dir / "analysis_steady.csv", steady.str());
    out << markdown.str();
    for (const auto& n : a.notes) err << "warning: " << n << "\n";
    for (const auto& png : render::write_analysis_plots(run_dir, run, embedded_experiment(), a))
      out << "analyze: wrote " << png << "\n";
    return 0;
  } catch (const AnalysisError& e) {
    err << "error: " << e.what() << "\n";
    return 2;
  } catch (const CaseFileError& e) {
    err << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    err << "error: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace bubblebed
