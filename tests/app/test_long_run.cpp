// A study's long run (app/study/long_run.hpp) on a small bed (100
// particles, 0.02 m wide): a finished run is kept as it is when it differs
// from the study's only in what it wrote beside its results (its series and
// frames), and a finished run of another case is refused, naming the key.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "app/study/long_run.hpp"
#include "tests/app/cli_outcome.hpp"

using namespace bubblebed;
namespace fs = std::filesystem;

namespace {

Case small_bed() {
  Case c;
  c.domain_width = 0.02;
  c.particle_count = 100;
  c.grid_nx = 4;
  c.threads = 1;
  return c;
}

}  // namespace

TEST(LongRun, AFinishedRunIsKeptWhateverItsSeriesAndFramesAnotherCaseIsRefused) {
  fs::remove_all("long_run");
  const fs::path run = long_run_dir("long_run", "row", 1);
  // the run made by hand, with series and frames every step
  const Outcome made =
      cli({"run", "--domain_width", "0.02", "--particle_count", "100", "--grid_nx", "4",
           "--threads", "1", "--pack_file", "long_run/packed_s1.bbck", "--run_dir", run.string(),
           "--end_time", "0.002", "--output_interval", "5e-5", "--frame_interval", "1e-3"});
  ASSERT_EQ(made.code, 0) << made.err;
  const std::string diagnostics = file_text((run / "diagnostics.csv").string());
  const auto written = fs::last_write_time(run / "diagnostics.csv");
  const Case base = small_bed();
  std::ostringstream out, err;
  EXPECT_EQ(ensure_long_run(base, base, "row", 1, "long_run", 0.002, out, err), ExitCode::ok)
      << err.str();
  EXPECT_NE(out.str().find("(finished)"), std::string::npos) << out.str();
  EXPECT_EQ(file_text((run / "diagnostics.csv").string()), diagnostics);
  EXPECT_EQ(fs::last_write_time(run / "diagnostics.csv"), written);
  // another inlet velocity: not the run the study asks for
  Case other = base;
  other.inlet_velocity = 1.2;
  std::ostringstream said;
  EXPECT_EQ(
      code_of(said,
              [&] { return ensure_long_run(base, other, "row", 1, "long_run", 0.002, out, said); }),
      2);
  EXPECT_NE(said.str().find("inlet_velocity = 1.2 given"), std::string::npos) << said.str();
  EXPECT_EQ(file_text((run / "diagnostics.csv").string()), diagnostics);
  fs::remove_all("long_run");
}
