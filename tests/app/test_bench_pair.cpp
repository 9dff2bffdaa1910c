// `bubblebed bench pair` on a 100-particle bed: the run alone and the two
// side by side are real child processes of the app, each timed; the
// scratch directory of their run directories is gone afterwards.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "app/bench/bench_pair.hpp"
#include "app/command/exit_code.hpp"

using namespace bubblebed;
namespace fs = std::filesystem;

namespace {

// The temporary directory of the test's own (TMPDIR), and what it holds.
struct OwnTemporaryDirectory {
  fs::path path = fs::absolute("bench_pair_tmp");
  std::string saved;
  bool had;
  OwnTemporaryDirectory() {
    const char* tmp = std::getenv("TMPDIR");
    had = tmp != nullptr;
    if (had) saved = tmp;
    fs::remove_all(path);
    fs::create_directories(path);
    setenv("TMPDIR", path.c_str(), 1);
  }
  ~OwnTemporaryDirectory() {
    if (had) {
      setenv("TMPDIR", saved.c_str(), 1);
    } else {
      unsetenv("TMPDIR");
    }
    fs::remove_all(path);
  }
  bool empty() const { return fs::is_empty(path); }
};

}  // namespace

TEST(BenchPair, TimesARunAloneAndTwoSideBySideAndLeavesNothing) {
  Case c;
  c.domain_width = 0.02;
  c.particle_count = 100;
  c.grid_nx = 4;
  c.pack_file = "bench_pair_packed.bbck";
  fs::remove(c.pack_file);
  const OwnTemporaryDirectory tmp;
  std::ostringstream out, err;
  EXPECT_EQ(bench_pair(c, 0.01, BUBBLEBED_APP, out, err), ExitCode::ok) << err.str();
  EXPECT_NE(out.str().find("alone: "), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("side by side: "), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("times the run alone"), std::string::npos) << out.str();
  EXPECT_TRUE(fs::exists(c.pack_file)) << "packed first, as a run would";
  EXPECT_TRUE(tmp.empty()) << "the runs' scratch directory removed";
  // a run that fails (the pack file of another bed) is said, with its log
  Case other = c;
  other.particle_count = 120;
  std::ostringstream out2, err2;
  EXPECT_EQ(bench_pair(other, 0.01, BUBBLEBED_APP, out2, err2), ExitCode::failed);
  EXPECT_NE(err2.str().find("a run failed"), std::string::npos) << err2.str();
  EXPECT_TRUE(tmp.empty()) << "the runs' scratch directory removed";
}
