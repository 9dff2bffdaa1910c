#include "report/run_report.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "report/html_page.hpp"
#include "report/markdown_html.hpp"
#include "solver/config/case_keys.hpp"

namespace bubblebed {

namespace fs = std::filesystem;

namespace {

// The frames shown in the strip [choice: a row that fits a screen].
constexpr int kStripFrames = 8;

std::string read_text(const fs::path& file) { return page_source_text(file.string()); }

std::string link(const std::string& file, const std::string& text) {
  return "<a href=\"" + html_escape(file) + "\">" + html_escape(text) + "</a>";
}

std::string case_section(const Case& c) {
  const auto rows = case_rows(c);
  std::vector<CaseRow> changed;
  std::copy_if(rows.begin(), rows.end(), std::back_inserter(changed),
               [](const CaseRow& r) { return r.changed(); });
  const std::string differ = changed.size() == 1 ? " key differs" : " keys differ";
  std::string html = "<h2>The case</h2>\n<p>" + std::to_string(changed.size()) + differ +
                     " from the paper's default (" + link("case.toml", "case.toml") +
                     ", every key):</p>\n";
  if (!changed.empty()) html += case_table(changed);
  return html + "<details><summary>All " + std::to_string(rows.size()) +
         " keys</summary>\n" + case_table(rows) + "</details>\n";
}

// The plots of `analyze`, in the order a reader follows them.
const std::pair<const char*, const char*> kPlots[] = {
    {"bed_height.png", "Bed height against time, the experiment overlaid"},
    {"solids_fraction.png", "Solids fraction on the probe line, the experiment overlaid"},
    {"relative_pressure.png", "Relative pressure on the probe line, the experiment overlaid"},
    {"pressure_spectrum.png", "Power spectrum of the relative pressure"},
    {"pressure_psd.png", "The pressure's Welch spectrum against the experiment's measured one"},
    {"bubble_sizes.png", "Bubble size against height, Darton et al. (1977)"},
    {"bubble_rise.png", "Bubble rise velocity against size, Pyle & Harrison (1967)"}};

std::string plots_section(const fs::path& dir) {
  std::string figures;
  for (const auto& [file, caption] : kPlots)
    if (fs::exists(dir / file)) figures += html_figure(file, caption);
  if (figures.empty()) return "";  // the analysis section says to run analyze
  return "<h2>Plots</h2>\n<div class=\"figures\">\n" + figures + "</div>\n";
}

// frames/<scene>_<index>.png of the first scene that has frames, sorted.
std::vector<std::string> frame_files(const fs::path& dir, std::string& scene) {
  std::map<std::string, std::vector<std::string>> by_scene;
  if (fs::is_directory(dir / "frames"))
    for (const auto& e : fs::directory_iterator(dir / "frames")) {
      const std::string name = e.path().filename().string();
      const auto underscore = name.rfind('_');
      if (e.path().extension() == ".png" && underscore != std::string::npos)
        by_scene[name.substr(0, underscore)].push_back(name);
    }
  if (by_scene.empty()) return {};
  const auto pick = by_scene.count("combined") ? by_scene.find("combined") : by_scene.begin();
  scene = pick->first;
  std::sort(pick->second.begin(), pick->second.end());
  return pick->second;
}

// The middle frame, as frames/NAME ("" without frames).
std::string poster_frame(const fs::path& dir) {
  std::string scene;
  const auto frames = frame_files(dir, scene);
  return frames.empty() ? "" : "frames/" + frames[frames.size() / 2];
}

std::string frames_section(const fs::path& dir) {
  std::string scene;
  const auto frames = frame_files(dir, scene);
  if (frames.empty()) return "";
  std::string html = "<h2>Frames</h2>\n<p>" + std::to_string(frames.size()) + " frames of the " +
                     scene + " scene in <code>frames/</code>; " +
                     std::to_string(std::min<std::size_t>(kStripFrames, frames.size())) +
                     " of them, evenly spaced:</p>\n<div class=\"strip\">\n";
  const std::size_t n = std::min<std::size_t>(kStripFrames, frames.size());
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t at = n == 1 ? 0 : k * (frames.size() - 1) / (n - 1);
    html += html_figure("frames/" + frames[at], frames[at]);
  }
  return html + "</div>\n";
}

// poster: a frame shown on the video before it plays ("" = none).
std::string animation_section(const fs::path& dir, const std::string& poster) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir)) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::string html;
  for (const fs::path& f : files) {
    const std::string name = f.filename().string(), ext = f.extension().string();
    if (ext == ".mp4")
      html += "<p>" + link(name, name) + " (H.264: slides and browsers)</p>\n<video src=\"" +
              html_escape(name) + "\"" +
              (poster.empty() ? "" : " poster=\"" + html_escape(poster) + "\"") +
              " controls loop muted preload=\"metadata\"></video>\n";
    else if (ext == ".ogv")  // Chromium and Firefox no longer play Theora: a link
      html += "<p>" + link(name, name) + " (Ogg Theora: VLC, mpv)</p>\n";
    else if (ext == ".gif")
      html += "<p>" + link(name, name) + " (a small looping picture for slides)</p>\n<img class=\"animation\" src=\"" +
              html_escape(name) + "\" alt=\"" + html_escape(name) + "\">\n";
  }
  return html.empty() ? "" : "<h2>Animation</h2>\n" + html;
}

// summary.txt's time split "(DEM 11.2, local porosity 14.7, ...)" as a table.
std::string time_split_section(const fs::path& dir) {
  const std::string text = read_text(dir / "summary.txt");
  if (text.empty()) return "";
  std::string html = "<h2>Time split</h2>\n<pre>" + html_escape(text) + "</pre>\n";
  // the last segment's line (a restarted run appends one per segment)
  const auto line = text.rfind("wall per simulated second (");
  const auto open = line == std::string::npos ? line : text.find('(', line),
             close = open == std::string::npos ? open : text.find(')', open);
  if (open == std::string::npos || close == std::string::npos) return html;
  std::vector<std::pair<std::string, double>> parts;
  double total = 0.0;
  std::istringstream in(text.substr(open + 1, close - open - 1));
  for (std::string part; std::getline(in, part, ',');) {
    const auto space = part.find_last_of(' ');
    if (space == std::string::npos) continue;
    const double s = std::atof(part.c_str() + space + 1);
    parts.push_back({part.substr(part.find_first_not_of(' '), space - part.find_first_not_of(' ')), s});
    total += s;
  }
  if (!(total > 0.0)) return html;
  html += "<p>The last segment of the run, by part:</p>\n<table><thead><tr><th>part</th>"
          "<th>s wall per simulated s</th><th>share</th></tr></thead><tbody>\n";
  char cells[64];
  for (const auto& [name, s] : parts) {
    std::snprintf(cells, sizeof cells, "</td><td>%.1f</td><td>%.0f%%", s, 100.0 * s / total);
    html += "<tr><td>" + html_escape(name) + cells + "</td></tr>\n";
  }
  return html + "</tbody></table>\n";
}

std::string files_section(const fs::path& dir) {
  const std::pair<const char*, const char*> files[] = {
      {"open_in_paraview.py", "the three scenes in ParaView: paraview --script=open_in_paraview.py"},
      {"particles.pvd", "particle series (ParaView)"},
      {"fields.pvd", "grid field series (ParaView)"},
      {"diagnostics.csv", "the signals, every diagnostics_interval"},
      {"bubbles.csv", "every bubble of every census, tracked"},
      {"analysis.csv", "the analysis table, long form"},
      {"analysis_steady.csv", "the steady part's statistics"},
      {"analysis_bubble_sizes.csv", "bubble diameter by height"},
      {"analysis_bubble_rises.csv", "bubble rise velocity of each track"},
      {"case.toml", "the resolved case"}};
  std::string html = "<h2>Files</h2>\n<ul>\n";
  for (const auto& [file, what] : files)
    if (fs::exists(dir / file)) html += "<li>" + link(file, file) + ": " + html_escape(what) + "</li>\n";
  return html + "</ul>\n";
}

}  // namespace

std::vector<CaseRow> case_rows(const Case& c) {
  const Case defaults;
  std::vector<CaseRow> rows;
  for (const CaseKey& k : case_keys())
    rows.push_back({k.name, key_value_text(k, c), key_value_text(k, defaults), key_help(k)});
  return rows;
}

std::string case_table(const std::vector<CaseRow>& rows) {
  std::string html = "<table><thead><tr><th>key</th><th>value</th><th>default</th><th>meaning</th>"
                     "</tr></thead><tbody>\n";
  for (const CaseRow& r : rows)
    html += std::string(r.changed() ? "<tr class=\"changed\">" : "<tr>") + "<td><code>" +
            html_escape(r.key) + "</code></td><td>" + html_escape(r.value) + "</td><td>" +
            html_escape(r.default_value) + "</td><td>" + html_escape(r.help) + "</td></tr>\n";
  return html + "</tbody></table>\n";
}

std::string write_run_report(const std::string& run_dir, const Case& c) {
  const fs::path dir(run_dir);
  const std::string analysis = read_text(dir / "analysis.md");
  // what the run shows first; a section with nothing in it is left out
  const std::string body =
      animation_section(dir, poster_frame(dir)) + "<h2>The analysis</h2>\n" +
      (analysis.empty() ? "<p>Not yet: run <code>bubblebed analyze " + html_escape(run_dir) +
                              "</code>.</p>\n"
                        : markdown_to_html(analysis)) +
      plots_section(dir) + frames_section(dir) + case_section(c) + time_split_section(dir) +
      files_section(dir);
  const fs::path file = dir / "report.html";
  const std::string name = dir.lexically_normal().filename().string();
  return write_html_page(file.string(), "bubblebed run: " + (name.empty() ? run_dir : name), body);
}

}  // namespace bubblebed
