#include "analysis/bubble_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "analysis/bubble_correlations.hpp"
#include "analysis/csv_table.hpp"

namespace bubblebed {

namespace {

constexpr const char* kHeader = "t_s,id,event,cells,x_m,y_m,area_m2,diameter_m,bottom_m,top_m";

BubbleRow parse_row(const std::string& line, const std::string& where) {
  std::istringstream in(line);
  BubbleRow r;
  char c[9] = {};
  in >> r.t_s >> c[0] >> r.id >> c[1];
  std::getline(in, r.event, ',');
  in >> r.cells >> c[2] >> r.x_m >> c[3] >> r.y_m >> c[4] >> r.area_m2 >> c[5] >> r.diameter_m >>
      c[6] >> r.bottom_m >> c[7] >> r.top_m;
  const bool commas = std::all_of(c, c + 8, [](char k) { return k == ','; });
  const bool known = r.event == "present" || r.event == "erupted" || r.event == "merged" ||
                     r.event == "vanished";
  if (in.fail() || !commas || !known || !(in >> std::ws).eof())
    throw AnalysisError(where + ": not a row of " + kHeader + ": " + line);
  return r;
}

// Is the sighting counted: large enough, in the steady part?
bool counted(const BubbleRow& r, const BubbleConditions& c) {
  return r.cells >= c.min_cells && r.t_s >= c.start_s - 1e-9 && r.t_s <= c.end_s + 1e-9;
}

// The ids of the tracks that reach min_cells.
std::map<long, bool> large_tracks(const std::vector<BubbleRow>& rows, int min_cells) {
  std::map<long, bool> large;
  for (const BubbleRow& r : rows) large[r.id] = large[r.id] || r.cells >= min_cells;
  return large;
}

// The window holding t, or -1.
int window_of(double t, const BubbleConditions& c, int windows) {
  const int k = static_cast<int>(std::floor((t - c.start_s) / kBubbleWindow + 1e-9));
  return k >= 0 && k < windows ? k : -1;
}

void count_and_eruptions(const std::vector<BubbleRow>& rows, const BubbleConditions& c,
                         BubbleStatistics& s) {
  std::vector<double> sightings(s.windows, 0.0), eruptions(s.windows, 0.0);
  const auto large = large_tracks(rows, c.min_cells);
  for (const BubbleRow& r : rows) {
    const int k = window_of(r.t_s, c, s.windows);
    if (k < 0) continue;
    if (r.event == "present" && r.cells >= c.min_cells) sightings[k] += 1.0;
    if (r.event == "erupted" && large.at(r.id)) eruptions[k] += 1.0;
  }
  const double censuses = std::round(kBubbleWindow / c.census_interval_s);
  for (double& v : sightings) v /= censuses;
  for (double& v : eruptions) v /= kBubbleWindow;
  s.count = figure_stats(sightings);
  s.eruptions_per_s = figure_stats(eruptions);
}

void sizes_by_height(const std::vector<BubbleRow>& rows, const BubbleConditions& c,
                     BubbleStatistics& s) {
  std::map<int, std::vector<double>> bins;
  std::vector<double> all;
  for (const BubbleRow& r : rows)
    if (r.event == "present" && counted(r, c)) {
      bins[static_cast<int>(std::floor(r.y_m / kHeightBin))].push_back(r.diameter_m);
      all.push_back(r.diameter_m);
    }
  s.diameter_m = figure_stats(all);
  for (const auto& [bin, d] : bins) {
    const FigureStats f = figure_stats(d);
    const double h = (bin + 0.5) * kHeightBin;
    s.sizes.push_back({h, f.n, f.mean, f.std,
                       darton_diameter(c.inlet_velocity - c.minimum_fluidization, h, c.gravity)});
  }
}

void rises(const std::vector<BubbleRow>& rows, const BubbleConditions& c, BubbleStatistics& s) {
  struct Track {
    std::vector<double> t, y, d;
  };
  std::map<long, Track> tracks;
  for (const BubbleRow& r : rows)
    if (r.event == "present" && counted(r, c) && r.bottom_m > 0.0) {
      Track& k = tracks[r.id];
      k.t.push_back(r.t_s);
      k.y.push_back(r.y_m);
      k.d.push_back(r.diameter_m);
    }
  std::vector<double> k2, swarm;
  const double excess = c.inlet_velocity - c.minimum_fluidization;
  for (const auto& [id, k] : tracks) {
    if (static_cast<int>(k.t.size()) < kMinRiseCensuses) continue;
    BubbleRise b{id, static_cast<int>(k.t.size())};
    b.diameter_m = figure_stats(k.d).mean;
    b.height_m = figure_stats(k.y).mean;
    b.velocity_m_s = fitted_slope(k.t, k.y);
    const double scale = std::sqrt(c.gravity * b.diameter_m);
    b.coefficient = b.velocity_m_s / scale;
    s.rises.push_back(b);
    k2.push_back(b.coefficient);
    swarm.push_back((b.velocity_m_s - excess) / scale);
  }
  s.rise_coefficient = figure_stats(k2);
  s.swarm_coefficient = figure_stats(swarm);
}

}  // namespace

std::vector<BubbleRow> read_bubble_rows(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw AnalysisError("cannot read " + path);
  std::string line;
  std::getline(in, line);
  if (line != kHeader) throw AnalysisError(path + ":1: header is not " + std::string(kHeader));
  std::vector<BubbleRow> rows;
  for (int n = 2; std::getline(in, line); ++n)
    if (!line.empty()) rows.push_back(parse_row(line, path + ":" + std::to_string(n)));
  return rows;
}

double fitted_slope(const std::vector<double>& t, const std::vector<double>& y) {
  const double n = static_cast<double>(t.size());
  if (t.size() < 2) return NAN;
  double mt = 0.0, my = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    mt += t[k] / n;
    my += y[k] / n;
  }
  double sty = 0.0, stt = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    sty += (t[k] - mt) * (y[k] - my);
    stt += (t[k] - mt) * (t[k] - mt);
  }
  return stt > 0.0 ? sty / stt : NAN;
}

BubbleStatistics bubble_statistics(const std::vector<BubbleRow>& rows,
                                   const BubbleConditions& c) {
  BubbleStatistics s;
  s.present = true;
  s.conditions = c;
  s.start_s = c.start_s;
  s.end_s = c.end_s;
  s.windows = std::max(0, static_cast<int>(std::floor((c.end_s - c.start_s) / kBubbleWindow + 1e-9)));
  count_and_eruptions(rows, c, s);
  sizes_by_height(rows, c, s);
  rises(rows, c, s);
  return s;
}

}  // namespace bubblebed
