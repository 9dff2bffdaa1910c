// A refused or failed command leaves the disk as it found it: no new run
// directory, lock or case.toml, no pack file half made, and an existing pack
// file is replaced only when asked (pack --overwrite). One test per class.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/app/cli_outcome.hpp"

using namespace bubblebed;
namespace fs = std::filesystem;

namespace {

// The small bed (100 particles, 0.02 m wide) into stray/.
Outcome small(std::vector<std::string> args) {
  for (const char* a : {"--domain_width", "0.02", "--particle_count", "100", "--grid_nx", "4",
                        "--pack_file", "stray/packed.bbck", "--threads", "1"})
    args.push_back(a);
  return cli(args);
}

// Every path under dir, as text (empty when dir is absent).
std::vector<std::string> tree(const fs::path& dir) {
  std::vector<std::string> paths;
  if (fs::exists(dir))
    for (const auto& e : fs::recursive_directory_iterator(dir)) paths.push_back(e.path().string());
  std::sort(paths.begin(), paths.end());
  return paths;
}

}  // namespace

TEST(NoStrayFiles, ARestartOfNoRunMakesNoDirectory) {
  fs::remove_all("stray");
  const Outcome o = small({"run", "--restart", "--run_dir", "stray/none"});
  EXPECT_EQ(o.code, exit_status(ExitCode::bad_input));
  EXPECT_NE(o.err.find("no checkpoint stray/none/checkpoint.bbck"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists("stray/none")) << "a lock or a folder left behind";
}

TEST(NoStrayFiles, ABadValueWritesNothing) {
  fs::remove_all("stray");
  const Outcome o = small({"run", "--inlet_velocity", "-1", "--run_dir", "stray/run"});
  EXPECT_EQ(o.code, exit_status(ExitCode::bad_input));
  EXPECT_TRUE(tree("stray").empty());
}

TEST(NoStrayFiles, LiveWithNoFramesIsRefusedWritingNothing) {
  fs::remove_all("stray");
  const Outcome o = small({"run", "--live", "--frame_interval", "0", "--run_dir", "stray/run"});
  EXPECT_EQ(o.code, exit_status(ExitCode::bad_input));
  EXPECT_NE(o.err.find("--live shows the run's frames, and frame_interval = 0 draws none: give "
                       "--frame_interval"),
            std::string::npos)
      << o.err;
  EXPECT_TRUE(tree("stray").empty());
}

TEST(NoStrayFiles, ARunWhoseBedDoesNotSettleLeavesNoRunDirectoryNorPackFile) {
  fs::remove_all("stray");
  const Outcome o = small({"run", "--pack_min_time", "0", "--pack_max_time", "0.002",
                           "--run_dir", "stray/run"});
  EXPECT_EQ(o.code, exit_status(ExitCode::failed)) << o.err;
  EXPECT_NE(o.err.find("not settled after pack_max_time = 0.002 s"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists("stray/run")) << "case.toml or the lock left behind";
  EXPECT_FALSE(fs::exists("stray/packed.bbck"));
}

TEST(NoStrayFiles, ARefusedRunLeavesTheRunThereAsItWas) {
  fs::remove_all("stray");
  const Outcome first = small({"run", "--end_time", "0.002", "--run_dir", "stray/run"});
  ASSERT_EQ(first.code, 0) << first.err;
  // a run ends with what to do next: analyze, ParaView (it wrote series), run on
  for (const char* next : {"\nNext:\n  bubblebed analyze stray/run ",
                           "\n  paraview --script=stray/run/open_in_paraview.py ",
                           "\n  bubblebed run --restart --run_dir stray/run --end_time T "})
    EXPECT_NE(first.out.find(next), std::string::npos) << next << " in " << first.out;
  const std::string before = file_text("stray/run/case.toml");
  const std::vector<std::string> files = tree("stray/run");
  const Outcome again = small({"run", "--end_time", "0.004", "--run_dir", "stray/run"});
  EXPECT_EQ(again.code, exit_status(ExitCode::bad_input));
  EXPECT_NE(again.err.find("holds a run already"), std::string::npos) << again.err;
  EXPECT_EQ(file_text("stray/run/case.toml"), before);
  EXPECT_EQ(tree("stray/run"), files);
}

TEST(NoStrayFiles, PackReplacesAPackFileOnlyWithOverwrite) {
  fs::remove_all("stray");
  ASSERT_EQ(small({"pack"}).code, 0);
  const std::string bed = file_text("stray/packed.bbck");
  const Outcome again = small({"pack", "--pack_seed", "2"});
  EXPECT_EQ(again.code, exit_status(ExitCode::bad_input));
  EXPECT_NE(again.err.find("pack_file = stray/packed.bbck is there already: --overwrite replaces "
                           "it"),
            std::string::npos)
      << again.err;
  EXPECT_EQ(file_text("stray/packed.bbck"), bed);
  ASSERT_EQ(small({"pack", "--pack_seed", "2", "--overwrite"}).code, 0);
  EXPECT_NE(file_text("stray/packed.bbck"), bed) << "another seed, another bed";
}
