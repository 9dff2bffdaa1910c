#include "app/analyze_command.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "render/analysis_plots.hpp"
#include "analysis/csv_table.hpp"
#include "analysis/experiment.hpp"
#include "analysis/report.hpp"

namespace bubblebed {

namespace {

namespace fs = std::filesystem;

// Case keys shown in the header of the analysis, when present.
const char* const kShownCaseKeys[] = {"coupling", "inlet_velocity", "end_time", "cfd_dt",
                                      "particle_count"};

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

// A flat TOML file as key -> value text (quotes removed). Throws
// AnalysisError "FILE:LINE: ..." on a line that is not `key = value`.
std::map<std::string, std::string> read_flat_toml(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw AnalysisError("cannot open " + file.string());
  std::map<std::string, std::string> keys;
  std::string line;
  for (int line_number = 1; std::getline(in, line); ++line_number) {
    // Drop a comment: '#' outside a quoted string.
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
      if (line[i] == '"') quoted = !quoted;
      if (line[i] == '#' && !quoted) { line.resize(i); break; }
    }
    line = trim(line);
    if (line.empty()) continue;
    const auto eq = line.find('=');
    const std::string key = eq == std::string::npos ? "" : trim(line.substr(0, eq));
    std::string value = eq == std::string::npos ? "" : trim(line.substr(eq + 1));
    if (key.empty() || value.empty())
      throw AnalysisError(file.string() + ":" + std::to_string(line_number) +
                          ": expected key = value, got '" + line + "'");
    if (value.size() >= 2 && value.front() == '"' && value.back() == '"')
      value = value.substr(1, value.size() - 2);
    keys[key] = value;
  }
  return keys;
}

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
RunSeries read_run_series(const fs::path& file, std::vector<std::string>& notes) {
  std::ifstream in(file);
  if (!in) throw AnalysisError("cannot open " + file.string());
  const CsvTable table = read_csv(in, file.string());
  const std::vector<double>& t = require_column(table, "t_s", file);
  const std::pair<const char*, bool> used[] = {
      {"solids_fraction_45mm", true}, {"pressure_45mm_Pa", true}, {"bed_height_p99_m", true},
      {"bed_height_top_m", false},    {"bed_height_profile_m", false}};
  std::vector<const std::vector<double>*> columns;
  for (const auto& [name, required] : used) {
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
  run.solids_fraction = series(columns[0]);
  run.pressure = series(columns[1]);
  run.bed_height_p99 = series(columns[2]);
  run.bed_height_top = series(columns[3]);
  run.bed_height_profile = series(columns[4]);
  run.step_s = median_step(run.solids_fraction.t_s);
  return run;
}

std::vector<std::string> describe(const std::map<std::string, std::string>& case_keys,
                                  const RunSeries& run) {
  std::ostringstream keys;
  keys << "case:";
  for (const char* key : kShownCaseKeys) {
    const auto it = case_keys.find(key);
    if (it != case_keys.end()) keys << " " << key << " = " << it->second << ";";
  }
  std::ostringstream data;
  const auto& t = run.solids_fraction.t_s;
  data << "diagnostics: " << t.size() << " rows";
  if (!t.empty()) data << ", t = " << t.front() << " to " << t.back() << " s, step " << run.step_s
                       << " s";
  return {keys.str(), data.str()};
}

// A note when the diagnostics stop before the case's end time.
void check_end_time(const std::map<std::string, std::string>& case_keys, const RunSeries& run,
                    std::vector<std::string>& notes) {
  const auto it = case_keys.find("end_time");
  if (it == case_keys.end() || run.solids_fraction.t_s.empty()) return;
  const double end_time = std::strtod(it->second.c_str(), nullptr);
  const double last = run.solids_fraction.t_s.back();
  if (!(last < end_time - 1.5 * run.step_s)) return;
  std::ostringstream note;
  note << "the diagnostics end at t = " << last << " s, before end_time = " << it->second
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
    const auto case_keys = read_flat_toml(dir / "case.toml");
    const RunSeries run = read_run_series(dir / "diagnostics.csv", notes);
    check_end_time(case_keys, run, notes);
    RunAnalysis a = analyze_run(run, embedded_experiment());
    a.title = run_dir;
    a.description = describe(case_keys, run);
    a.notes.insert(a.notes.begin(), notes.begin(), notes.end());
    std::ostringstream markdown, csv, spectra;
    write_markdown(a, markdown);
    write_csv(a, csv);
    write_spectra_csv(a, spectra);
    write_file(dir / "analysis.md", markdown.str());
    write_file(dir / "analysis.csv", csv.str());
    write_file(dir / "analysis_spectra.csv", spectra.str());
    out << markdown.str();
    for (const auto& n : a.notes) err << "warning: " << n << "\n";
    for (const auto& png : render::write_analysis_plots(run_dir, run, embedded_experiment(), a))
      out << "analyze: wrote " << png << "\n";
    return 0;
  } catch (const AnalysisError& e) {
    err << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    err << "error: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace bubblebed
