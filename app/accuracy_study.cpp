#include "app/accuracy_study.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "analysis/accuracy_errors.hpp"
#include "analysis/csv_table.hpp"
#include "app/accuracy_ladder.hpp"
#include "app/pack_command.hpp"
#include "app/run_command.hpp"
#include "app/run_statistics.hpp"
#include "render/plots.hpp"
#include "solver/run/checkpoint.hpp"
#include "solver/run/run_driver.hpp"
#include "solver/run/state_snapshot.hpp"

namespace bubblebed {
namespace {

namespace fs = std::filesystem;
using Row = Named<StudyRow>;

// The gas velocity is compared at the cell centres of the coarsest grid of
// the ladder below this height (the bed and its splashing zone).
constexpr int kSampleNx = 15, kSampleNy = 81;
constexpr double kSampleTop = 0.2;  // m

std::vector<double> parse_numbers(const std::string& option, const std::string& list) {
  std::vector<double> v;
  std::stringstream words(list);
  for (std::string w; std::getline(words, w, ',');) {
    char* end = nullptr;
    const double x = std::strtod(w.c_str(), &end);
    if (w.empty() || *end != '\0' || !(x > 0.0) || !std::isfinite(x))
      throw std::invalid_argument(option + ": \"" + w + "\" is not a positive number");
    v.push_back(x);
  }
  if (v.empty()) throw std::invalid_argument(option + " is empty");
  return v;
}

// The state the short horizons start from: given, or the case run from its
// packed bed for spin_up seconds (made once, kept in the study directory).
std::string start_state(const Case& c, const AccuracyStudyOptions& o, std::ostream& out,
                        std::ostream& err) {
  if (!o.start.empty()) return o.start;
  const std::string path = (fs::path(o.study_dir) / "start.bbck").string();
  if (fs::exists(path)) return path;
  const ModuleParameters m = module_parameters(c);
  Particles p;
  Dem dem(m.dem, static_cast<std::size_t>(c.particle_count));
  load_or_pack(c, m, p, dem, out, err);
  Simulation sim(c, m, p);
  out << "study: the start state: " << o.spin_up_s << " s of the case from its packed bed\n";
  const RunResult r = run_until(sim, std::lround(o.spin_up_s / c.cfd_dt), {});
  if (r.end != RunEnd::finished) throw StabilityError("the start state's run: " + r.guard);
  sim.save(path);
  return path;
}

struct HorizonResult {
  const Row* row = nullptr;
  std::string guard;                // why it stopped early ("" = it did not)
  double wall_per_s = 0.0;          // s wall per simulated second
  StepTimes per_s;                  // the split, s per simulated second
  std::vector<StateSnapshot> at;    // one per horizon reached
};

HorizonResult run_horizons(const Case& base, const Row& row, const std::string& start,
                           const std::vector<double>& horizons) {
  HorizonResult res;
  res.row = &row;
  const Case c = row_case(base, row.value);
  const ModuleParameters m = module_parameters(c);
  Particles p;
  Dem dem(m.dem, static_cast<std::size_t>(c.particle_count));
  read_checkpoint(start, c, p, dem);  // the particles (the gas: below)
  Simulation sim(c, m, p);
  if (!row.value.fresh_gas) sim.load(start);
  if (row.value.perturbed) sim.perturb_position(0, 1e-9 * c.particle_diameter);
  std::vector<double> sx, sy;
  cell_centres(kSampleNx, kSampleNy, c.domain_width, c.domain_height, sx, sy);
  const auto below = static_cast<std::size_t>(kSampleNx) *
                     static_cast<std::size_t>(kSampleTop / (c.domain_height / kSampleNy));
  sx.resize(below);
  sy.resize(below);
  const long first = sim.steps();
  double wall = 0.0;
  for (double h : horizons) {
    const RunResult r = run_until(sim, first + std::lround(h / c.cfd_dt), {});
    wall += r.wall_s;
    res.per_s += r.time;
    if (r.end != RunEnd::finished) {
      res.guard = r.end == RunEnd::stopped ? r.guard : "interrupted";
      break;
    }
    res.at.push_back(take_snapshot(sim, sx, sy));
  }
  const double simulated = (sim.steps() - first) * c.cfd_dt;
  res.wall_per_s = wall / simulated;
  res.per_s = res.per_s.scaled(1.0 / simulated);
  return res;
}

struct HorizonError {
  double position_dp = NAN, gas_l2 = NAN;
};

HorizonError horizon_error(const StateSnapshot& a, const StateSnapshot& b, double d_p) {
  std::vector<double> ga = a.gas_u, gb = b.gas_u;
  ga.insert(ga.end(), a.gas_v.begin(), a.gas_v.end());
  gb.insert(gb.end(), b.gas_v.begin(), b.gas_v.end());
  return {position_rms(a.x, a.y, b.x, b.y, d_p), relative_l2(ga, gb)};
}

using Errors = std::map<std::string, std::vector<HorizonError>>;  // row -> per horizon

Errors short_horizon_errors(const std::vector<HorizonResult>& results, double d_p) {
  std::map<std::string, const HorizonResult*> by_name;
  for (const auto& r : results) by_name[r.row->name] = &r;
  Errors e;
  for (const auto& r : results) {
    auto& v = e[r.row->name];
    const auto ref = by_name.find(r.row->value.compare_to);
    for (std::size_t h = 0; h < r.at.size(); ++h)
      v.push_back(ref == by_name.end() || h >= ref->second->at.size() || ref->second == &r
                      ? HorizonError{}
                      : horizon_error(r.at[h], ref->second->at[h], d_p));
  }
  return e;
}

// A value in a table: "-" for none (Markdown); csv_number() writes "nan".
std::string format(const char* fmt, double x) {
  if (std::isnan(x)) return "-";
  char s[64];
  std::snprintf(s, sizeof s, fmt, x);
  return s;
}

std::string csv_number(const char* fmt, double x) {
  return std::isnan(x) ? "nan" : format(fmt, x);
}

void write_text(const fs::path& file, const std::string& text) {
  std::ofstream f(file);
  f << text;
  if (!f) throw std::runtime_error("cannot write " + file.string());
}

void write_short_horizon(const fs::path& dir, const std::vector<HorizonResult>& results,
                         const Errors& errors, const std::vector<double>& horizons,
                         std::ostream& out) {
  std::ostringstream csv, md;
  csv << "row,knob,options,compare_to,wall_s_per_s,dem_s_per_s,local_porosity_s_per_s,"
         "grid_porosity_drag_s_per_s,gas_s_per_s";
  md << "| row | options | against | wall [s/s] | DEM | local porosity | grid porosity + drag | "
        "gas |";
  for (double h : horizons) {
    const std::string ms = format("%g", 1e3 * h);
    csv << ",position_rms_dp_" << ms << "ms,gas_l2_" << ms << "ms";
    md << " position RMS [d_p], " << ms << " ms | gas L2, " << ms << " ms |";
  }
  csv << ",stopped\n";
  std::ostringstream table;
  table << md.str() << "\n|";
  for (std::size_t k = 0; k < 8 + 2 * horizons.size(); ++k) table << " --- |";
  table << "\n";
  for (const auto& r : results) {
    const StudyRow& row = r.row->value;
    const std::string opts = *row.options ? row.options : "(the case's)";
    csv << r.row->name << "," << row.knob << ",\"" << row.options << "\"," << row.compare_to;
    table << "| " << r.row->name << " | " << opts << " | " << row.compare_to;
    for (double x : {r.wall_per_s, r.per_s.dem, r.per_s.local_porosity, r.per_s.grid_porosity,
                     r.per_s.gas}) {
      csv << "," << csv_number("%.4g", x);
      table << " | " << format("%.1f", x);
    }
    const auto& e = errors.at(r.row->name);
    for (std::size_t h = 0; h < horizons.size(); ++h) {
      const HorizonError x = h < e.size() ? e[h] : HorizonError{};
      csv << "," << csv_number("%.4g", x.position_dp) << "," << csv_number("%.4g", x.gas_l2);
      table << " | " << format("%.2e", x.position_dp) << " | " << format("%.2e", x.gas_l2);
    }
    csv << ",\"" << r.guard << "\"\n";
    table << (r.guard.empty() ? "" : " (stopped: " + r.guard + ")") << " |\n";
  }
  write_text(dir / "short_horizon.csv", csv.str());
  write_text(dir / "short_horizon.md", table.str());
  out << table.str() << "\n";
}

void write_orders(const fs::path& dir, const Errors& errors, const std::vector<double>& horizons,
                  std::ostream& out) {
  std::ostringstream md;
  md << "| knob | coarse | fine | ratio | horizon [ms] | order, positions | order, gas |\n"
        "| --- | --- | --- | --- | --- | --- | --- |\n";
  for (const OrderPair& pair : kOrderPairs) {
    const auto c = errors.find(pair.coarse), f = errors.find(pair.fine);
    if (c == errors.end() || f == errors.end()) continue;
    const StudyRow& coarse = find_name(kStudyRows, pair.coarse)->value;
    const StudyRow& fine = find_name(kStudyRows, pair.fine)->value;
    const double ratio = coarse.knob_value / fine.knob_value;
    for (std::size_t h = 0; h < horizons.size() && h < c->second.size() && h < f->second.size();
         ++h)
      md << "| " << coarse.knob << " | " << pair.coarse << " | " << pair.fine << " | "
         << format("%.3g", ratio) << " | " << format("%g", 1e3 * horizons[h]) << " | "
         << format("%.2f", observed_order(c->second[h].position_dp, f->second[h].position_dp,
                                          ratio))
         << " | "
         << format("%.2f", observed_order(c->second[h].gas_l2, f->second[h].gas_l2, ratio))
         << " |\n";
  }
  write_text(dir / "short_horizon_orders.md", md.str());
  out << md.str() << "\n";
}

// The knobs as the Pareto plots group them (seven colours); the chaos
// floor is not a setting and is left out.
const std::pair<const char*, const char*> kPlotGroups[] = {
    {"cfd_dt", "gas step cfd_dt"},
    {"dem_dt", "DEM step dem_dt"},
    {"grid", "grid"},
    {"local_porosity_interval", "kernel-sum interval"},
    {"gas_mass_tolerance", "SIMPLER tolerance"},
    {"gas_convection", "van Leer; float kernel"},
    {"kernel_precision", "van Leer; float kernel"},
    {"default", "default, combined, presets"},
    {"combined", "default, combined, presets"},
    {"preset", "default, combined, presets"},
};

// Error against wall time, one series of markers per group of knobs.
void plot_pareto(const fs::path& file, const std::string& title, const std::string& y_label,
                 const std::vector<std::pair<const Row*, std::pair<double, double>>>& points,
                 bool log_y) {
  std::map<std::string, render::Series> by_knob;
  for (const auto& [row, xy] : points) {
    if (!(xy.second > 0.0) || !std::isfinite(xy.second) || !std::isfinite(xy.first)) continue;
    const char* group = nullptr;
    for (const auto& [knob, name] : kPlotGroups)
      if (std::string(knob) == row->value.knob) group = name;
    if (!group) continue;
    render::Series& s = by_knob[group];
    s.name = group;
    s.style = render::LineStyle::markers;
    s.x.push_back(xy.first);
    s.y.push_back(xy.second);
  }
  std::vector<render::Series> series;
  for (auto& [knob, s] : by_knob) series.push_back(s);
  if (series.empty()) return;
  if (!log_y) {  // the ratio 1: the reference's own seed scatter
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& s : series)
      for (double x : s.x) {
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
    series.push_back({"the reference's seed scatter", {lo, hi}, {1.0, 1.0},
                      render::LineStyle::dashed});
  }
  render::plot_scatter(file.string(), title, "wall time per simulated second [s]", y_label, series,
                       log_y);
}

int short_horizon_study(const Case& c, const AccuracyStudyOptions& o, std::ostream& out,
                        std::ostream& err) {
  const std::vector<double> horizons = parse_numbers("--horizons", o.horizons);
  const std::vector<const Row*> rows = study_rows("--rows", o.rows);
  const std::string start = start_state(c, o, out, err);
  std::vector<HorizonResult> results;
  for (const Row* row : rows) {
    out << "study: " << row->name << " (" << (*row->value.options ? row->value.options : "the case")
        << ")" << std::endl;
    results.push_back(run_horizons(c, *row, start, horizons));
  }
  const Errors errors = short_horizon_errors(results, c.particle_diameter);
  const fs::path dir(o.study_dir);
  write_short_horizon(dir, results, errors, horizons, out);
  write_orders(dir, errors, horizons, out);
  std::vector<std::pair<const Row*, std::pair<double, double>>> points;
  for (const auto& r : results) {
    const auto& e = errors.at(r.row->name);
    if (!e.empty()) points.push_back({r.row, {r.wall_per_s, e.front().position_dp}});
  }
  // the shortest horizon: the later ones grow towards the chaos floor's
  plot_pareto(dir / "short_horizon_pareto.png",
              "particle positions " + format("%g", 1e3 * horizons.front()) +
                  " ms after one state, against the finest of each knob",
              "position RMS difference [d_p]", points, true);
  return 0;
}

// ---- statistics over long runs ----

fs::path run_dir_of(const fs::path& dir, const Row& row, int seed) {
  return dir / "runs" / (std::string(row.name) + "_s" + std::to_string(seed));
}

// Runs (or resumes, or finds finished) the long run of a row and a seed.
// Returns the run's exit code (0 done).
int ensure_long_run(const Case& base, const Row& row, int seed, const AccuracyStudyOptions& o,
                    std::ostream& out, std::ostream& err) {
  Case c = row_case(base, row.value);
  const fs::path run = run_dir_of(o.study_dir, row, seed);
  c.run_dir = run.string();
  c.end_time = o.duration_s;
  c.pack_seed = seed;
  c.pack_file = (fs::path(o.study_dir) / ("packed_s" + std::to_string(seed) + ".bbck")).string();
  c.output_interval = 0.05;
  c.output_fields = "solids_fraction";
  c.frame_interval = 0.0;
  c.validate();
  const bool resume = fs::exists(run / "checkpoint.bbck");
  out << "study: " << run.string() << (resume ? " (resumed or finished)" : "") << std::endl;
  return run_command(c, resume                               ? RunStart::Restart
                        : fs::exists(run / "diagnostics.csv") ? RunStart::Overwrite
                                                              : RunStart::Fresh,
                     out, err);
}

// s wall per simulated second of a run, from the last line of summary.txt.
double run_wall_per_s(const fs::path& run) {
  std::ifstream f(run / "summary.txt");
  double per_s = NAN;
  for (std::string line; std::getline(f, line);) {
    const auto k = line.find("s wall: ");
    if (k != std::string::npos) per_s = std::atof(line.c_str() + k + 8);
  }
  return per_s;
}

struct Figure {
  const char* name;
  double (*of)(const RunStatistics&);
};
const Figure kFigures[] = {
    {"solids_mean", [](const RunStatistics& s) { return s.solids_fraction.mean; }},
    {"solids_std", [](const RunStatistics& s) { return s.solids_fraction.std; }},
    {"solids_f_hz", [](const RunStatistics& s) { return s.solids_fraction.frequency_hz; }},
    {"pressure_mean_pa", [](const RunStatistics& s) { return s.pressure.mean; }},
    {"pressure_std_pa", [](const RunStatistics& s) { return s.pressure.std; }},
    {"pressure_f_hz", [](const RunStatistics& s) { return s.pressure.frequency_hz; }},
    {"bed_mean_m", [](const RunStatistics& s) { return s.bed_height.mean; }},
    {"bed_std_m", [](const RunStatistics& s) { return s.bed_height.std; }},
    {"bed_f_hz", [](const RunStatistics& s) { return s.bed_height.frequency_hz; }},
};

std::vector<double> mean_of(const std::vector<std::vector<double>>& v) {
  std::vector<double> m(v.front().size(), 0.0);
  for (const auto& x : v)
    for (std::size_t i = 0; i < m.size(); ++i) m[i] += x[i] / static_cast<double>(v.size());
  return m;
}

// A distance between distributions (the PDF's L1, the profile's RMS):
// the row's seeds against the reference's mean, and the reference's seeds
// against each other (the scatter).
template <class Distance>
ScatterComparison compare_distributions(const std::vector<std::vector<double>>& row,
                                        const std::vector<std::vector<double>>& ref,
                                        Distance distance) {
  const std::vector<double> ref_mean = mean_of(ref);
  ScatterComparison c;
  for (const auto& x : row) c.error += distance(x, ref_mean) / static_cast<double>(row.size());
  c.value = c.error;
  for (std::size_t a = 0; a < ref.size(); ++a)
    for (std::size_t b = a + 1; b < ref.size(); ++b)
      c.scatter = std::max(c.scatter, distance(ref[a], ref[b]));
  return c;
}

struct RowStatistics {
  const Row* row;
  std::vector<RunStatistics> seeds;
  double wall_per_s = NAN;  // mean over the seeds' runs
  std::vector<ScatterComparison> figures;  // kFigures, then the PDF and the profile
  double worst_ratio = 0.0;                // largest error / scatter (scatter > 0)
};

void compare_rows(std::vector<RowStatistics>& rows, const RowStatistics& ref) {
  const double bin = kPdfMax / kPdfBins;
  std::vector<std::vector<double>> ref_pdf, ref_profile;
  for (const auto& s : ref.seeds) {
    ref_pdf.push_back(s.solids_pdf);
    ref_profile.push_back(s.solids_profile);
  }
  for (RowStatistics& r : rows) {
    for (const Figure& f : kFigures) {
      std::vector<double> values, reference;
      for (const auto& s : r.seeds) values.push_back(f.of(s));
      for (const auto& s : ref.seeds) reference.push_back(f.of(s));
      r.figures.push_back(compare_to_reference(values, reference));
    }
    std::vector<std::vector<double>> pdf, profile;
    for (const auto& s : r.seeds) {
      pdf.push_back(s.solids_pdf);
      profile.push_back(s.solids_profile);
    }
    r.figures.push_back(compare_distributions(pdf, ref_pdf, [&](const auto& a, const auto& b) {
      return l1_distance(a, b, bin);
    }));
    r.figures.push_back(compare_distributions(
        profile, ref_profile, [](const auto& a, const auto& b) { return rms_difference(a, b); }));
    // a figure both reference seeds give alike (scatter 0: a frequency on the
    // same bin of the spectrum) has no ratio
    for (const auto& f : r.figures)
      if (f.scatter > 0.0) r.worst_ratio = std::max(r.worst_ratio, f.error / f.scatter);
  }
}

void write_statistics(const fs::path& dir, const std::vector<RowStatistics>& rows,
                      const std::string& reference, std::ostream& out) {
  std::vector<std::string> names;
  for (const Figure& f : kFigures) names.push_back(f.name);
  names.push_back("solids_pdf_l1");
  names.push_back("solids_profile_rms");
  std::ostringstream csv, md;
  csv << "row,options,seeds,wall_s_per_s";
  md << "Error / the reference's seed scatter (below 1: no difference; the reference: "
     << reference << ")\n\n| row | options | seeds | wall [s/s] |";
  for (const auto& n : names) {
    csv << "," << n << "," << n << "_reference," << n << "_error," << n << "_scatter";
    md << " " << n << " |";
  }
  csv << ",worst_ratio\n";
  md << " worst |\n|";
  for (std::size_t k = 0; k < names.size() + 5; ++k) md << " --- |";
  md << "\n";
  for (const RowStatistics& r : rows) {
    csv << r.row->name << ",\"" << r.row->value.options << "\"," << r.seeds.size() << ","
        << csv_number("%.4g", r.wall_per_s);
    md << "| " << r.row->name << " | " << (*r.row->value.options ? r.row->value.options : "-")
       << " | " << r.seeds.size() << " | " << format("%.1f", r.wall_per_s);
    for (const ScatterComparison& f : r.figures) {
      csv << "," << csv_number("%.5g", f.value) << "," << csv_number("%.5g", f.reference) << ","
          << csv_number("%.4g", f.error) << "," << csv_number("%.4g", f.scatter);
      md << " | " << (f.scatter > 0.0 ? format("%.2f", f.error / f.scatter) : "-");
    }
    csv << "," << csv_number("%.3g", r.worst_ratio) << "\n";
    md << " | " << format("%.2f", r.worst_ratio) << " |\n";
  }
  write_text(dir / "statistics.csv", csv.str());
  write_text(dir / "statistics.md", md.str());
  out << md.str() << "\n";
}

std::vector<int> parse_seeds(const std::string& list) {
  std::vector<int> seeds;
  for (double s : parse_numbers("--seeds", list)) {
    if (s != std::floor(s) || s > 2e9)
      throw std::invalid_argument("--seeds: " + format("%g", s) + " is not a positive integer");
    seeds.push_back(static_cast<int>(s));
  }
  return seeds;
}

int statistics_study(const Case& c, const AccuracyStudyOptions& o, std::ostream& out,
                     std::ostream& err) {
  std::vector<const Row*> rows = study_rows("--statistics", o.statistics);
  const Row* ref = study_rows("--reference", o.reference).front();
  if (std::find(rows.begin(), rows.end(), ref) == rows.end()) rows.insert(rows.begin(), ref);
  const std::vector<int> seeds = parse_seeds(o.seeds);
  std::vector<RowStatistics> stats;
  for (const Row* row : rows) {
    RowStatistics r{row, {}, 0.0, {}, 0.0};
    for (int seed : seeds) {
      const int code = ensure_long_run(c, *row, seed, o, out, err);
      const fs::path run = run_dir_of(o.study_dir, *row, seed);
      if (code == 130) return code;
      if (code != 0) {
        err << "study: " << run.string() << " did not finish (exit " << code
            << "); its statistics are left out\n";
        continue;
      }
      r.seeds.push_back(run_statistics(run.string(), c.probe_height));
      r.wall_per_s += run_wall_per_s(run) / static_cast<double>(seeds.size());
    }
    if (!r.seeds.empty()) stats.push_back(r);
  }
  if (stats.empty() || stats.front().row != ref || stats.front().seeds.size() < 2) {
    err << "error: the reference " << ref->name << " needs two finished seeds\n";
    return 3;
  }
  const RowStatistics reference = stats.front();
  compare_rows(stats, reference);
  write_statistics(o.study_dir, stats, ref->name, out);
  std::vector<std::pair<const Row*, std::pair<double, double>>> points;
  for (const auto& r : stats)
    if (r.row != ref) points.push_back({r.row, {r.wall_per_s, r.worst_ratio}});
  plot_pareto(fs::path(o.study_dir) / "statistics_pareto.png",
              "long runs: the largest error over the reference's seed scatter",
              "largest error / seed scatter [-]", points, false);
  return 0;
}

}  // namespace

int study_accuracy_command(const Case& c, const AccuracyStudyOptions& o, std::ostream& out,
                           std::ostream& err) {
  try {
    fs::create_directories(o.study_dir);
    if (!o.rows.empty()) short_horizon_study(c, o, out, err);
    if (!o.statistics.empty()) return statistics_study(c, o, out, err);
    return 0;
  } catch (const UnknownNameError& e) {
    err << "error: " << e.what() << "\n";
    return 2;
  } catch (const CaseError& e) {
    err << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    err << "error: " << e.what() << "\n";
    return 2;
  } catch (const StabilityError& e) {
    err << "error: study stopped: " << e.what() << "\n";
    return 3;
  }
}

}  // namespace bubblebed
