// The reports (report/run_report.hpp, report/markdown_html.hpp): the Markdown of
// bubblebed's tables as HTML, and RUN_DIR/report.html of a real small run
// opened in headless Chromium (Debian's chromium, scripts/install-deps.sh):
// no console message, every picture and video found (the page's own check,
// which a missing picture makes fail), a screenshot that is not blank.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/app/cli_outcome.hpp"
#include "report/markdown_html.hpp"
#include "render/png_file.hpp"

using namespace bubblebed;
namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& p) { return file_text(p.string()); }

int count_of(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// Chromium on PATH, or "".
std::string chromium() {
  for (const char* p : {"/usr/bin/chromium", "/usr/bin/chromium-browser"})
    if (fs::exists(p)) return p;
  return "";
}

// Runs headless Chromium on `page` with `what` (--dump-dom, --screenshot=F);
// returns stdout, stderr in `log`.
std::string headless(const std::string& page, const std::string& what, std::string& log) {
  const fs::path profile = fs::absolute("report_test_profile");
  fs::remove_all(profile);
  const std::string cmd =
      chromium() + " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
      "--disable-background-networking --disable-component-update --disable-sync "
      "--user-data-dir=" + profile.string() + " --enable-logging=stderr --v=0 "
      "--virtual-time-budget=5000 --window-size=1280,2000 " + what + " 'file://" +
      fs::absolute(page).string() + "' > report_test.out 2> report_test.err";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  log = read_text("report_test.err");
  return read_text("report_test.out");
}

void run(const std::vector<std::string>& args) {
  const Outcome o = cli(args);
  EXPECT_EQ(o.code, 0) << o.err;
}

}  // namespace

TEST(MarkdownHtml, TablesListsHeadingsAndEscaping) {
  const std::string html = markdown_to_html(
      "# Analysis: a<b\n\n- case: **x** & `y`\n- two\n\n| q | v |\n| --- | --- |\n| **f** | 1 "
      "|\n\ntext\nmore\n");
  EXPECT_NE(html.find("<h2>Analysis: a&lt;b</h2>"), std::string::npos) << html;
  EXPECT_NE(html.find("<ul>\n<li>case: <strong>x</strong> &amp; <code>y</code></li>\n<li>two</li>\n</ul>"),
            std::string::npos) << html;
  EXPECT_NE(html.find("<table>\n<thead><tr><th>q</th><th>v</th></tr>\n</thead><tbody>\n"
                      "<tr><td><strong>f</strong></td><td>1</td></tr>\n</tbody></table>"),
            std::string::npos) << html;
  EXPECT_NE(html.find("<p>text\nmore</p>"), std::string::npos) << html;
}

TEST(RunReport, OpensInHeadlessChromiumWithEveryPictureAndVideo) {
  ASSERT_FALSE(chromium().empty()) << "no chromium: install it (scripts/install-deps.sh)";
  fs::remove_all("report_run");
  run({"run", "--domain_width", "0.02", "--particle_count", "100", "--grid_nx", "4",
       "--pack_file", "report_run/packed.bbck", "--run_dir", "report_run/run", "--threads", "1",
       "--end_time", "0.1", "--frame_interval", "0.01", "--output_interval", "0.05",
       "--kernel_lambda", "1.5"});
  run({"analyze", "report_run/run"});
  const std::string page = "report_run/run/report.html";
  const std::string html = read_text(page);
  // the case's changed keys first, relative links only
  EXPECT_NE(html.find("<code>kernel_lambda</code></td><td>1.5</td><td>1.12</td>"),
            std::string::npos);
  EXPECT_EQ(html.find(fs::absolute("report_run").string()), std::string::npos);
  const int media = count_of(html, "<img ") + count_of(html, "<video ");
  // 3 plots (no pressure spectrum: a 0.1 s run has none, and the
  // experiment's spectrum is not drawn for a bed other than the
  // experiment's), 8 frames, the gif and the mp4
  EXPECT_EQ(media, 13);
  EXPECT_EQ(count_of(html, "<video src=\"combined.mp4\""), 1);

  std::string log;
  const std::string dom = headless(page, "--dump-dom", log);
  EXPECT_NE(dom.find("<body data-media=\"ok\""), std::string::npos) << dom.substr(0, 3000);
  EXPECT_NE(dom.find("All " + std::to_string(media) + " pictures and videos of this page were found."),
            std::string::npos);
  EXPECT_EQ(log.find("CONSOLE"), std::string::npos) << log;

  headless(page, "--screenshot=" + fs::absolute("report_test.png").string(), log);
  int w = 0, h = 0;
  const auto rgb = render::read_png("report_test.png", w, h);
  ASSERT_EQ(w, 1280);
  long dark = 0;  // text, plot lines, frames: not a blank white page
  for (std::size_t k = 0; k + 2 < rgb.size(); k += 3) dark += rgb[k] + rgb[k + 1] + rgb[k + 2] < 300;
  EXPECT_GT(dark, 0.01 * w * h);

  // the page's own check fails when a picture is missing, naming it
  fs::rename("report_run/run/bed_height.png", "report_run/bed_height.png");
  const std::string broken = headless(page, "--dump-dom", log);
  EXPECT_NE(broken.find("<body data-media=\"missing\""), std::string::npos);
  EXPECT_NE(broken.find("Not found (1 of " + std::to_string(media) + "): bed_height.png"),
            std::string::npos);
}
