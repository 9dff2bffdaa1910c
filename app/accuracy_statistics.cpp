#include "app/accuracy_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "analysis/accuracy_errors.hpp"
#include "app/accuracy_ladder.hpp"
#include "app/run_command.hpp"
#include "app/run_statistics.hpp"
#include "app/study_output.hpp"

namespace bubblebed {
namespace {

namespace fs = std::filesystem;
using Row = Named<StudyRow>;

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

}  // namespace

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
  ParetoPoints points;
  for (const auto& r : stats)
    if (r.row != ref) points.push_back({r.row, {r.wall_per_s, r.worst_ratio}});
  plot_pareto(fs::path(o.study_dir) / "statistics_pareto.png",
              "long runs: the largest error over the reference's seed scatter",
              "largest error / seed scatter [-]", points, false);
  return 0;
}

}  // namespace bubblebed
