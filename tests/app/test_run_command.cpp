// `bubblebed run` end to end on a small bed (100 particles, 0.02 m wide):
// the run directory, the refusal to overwrite a run, restart, and the
// stability guards: a guard stops the run with a message naming the
// quantity, the time and the step, exit code 3, and the last checkpoint
// is kept unchanged.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>

#include <filesystem>
#include <set>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "tests/app/cli_outcome.hpp"
#include "render/series_reader.hpp"
#include "solver/run/checkpoint.hpp"

using namespace bubblebed;
namespace fs = std::filesystem;

namespace {

// The command on the small bed, into small_run/.
Outcome bubblebed_cli(std::vector<std::string> args) {
  const std::vector<std::string> small = {
      "--domain_width", "0.02", "--particle_count", "100", "--grid_nx", "4",
      "--pack_file", "small_run/packed.bbck", "--run_dir", "small_run/run", "--threads", "1"};
  args.insert(args.end(), small.begin(), small.end());
  return cli(args);
}

std::string file_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// `bubblebed run` of the small bed with `extra` options, in a process of
// its own (a fork of this multi-threaded test process could not safely
// start OpenMP or Mesa threads), stderr to `err_file`; file_size_limit > 0
// sets RLIMIT_FSIZE in the child.
pid_t spawn_small_run(const std::vector<std::string>& extra, const char* err_file,
                      rlim_t file_size_limit = 0) {
  std::vector<std::string> args = {BUBBLEBED_APP, "run", "--domain_width", "0.02",
                                   "--particle_count", "100", "--grid_nx", "4", "--pack_file",
                                   "small_run/packed.bbck", "--run_dir", "small_run/run",
                                   "--threads", "1"};
  args.insert(args.end(), extra.begin(), extra.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t child = fork();
  if (child == 0) {
    if (file_size_limit > 0) {
      const rlimit limit{file_size_limit, file_size_limit};
      setrlimit(RLIMIT_FSIZE, &limit);
    }
    freopen("/dev/null", "w", stdout);
    freopen(err_file, "w", stderr);
    execv(BUBBLEBED_APP, argv.data());
    _exit(127);
  }
  return child;
}

}  // namespace

TEST(RunCommand, WritesTheRunDirectoryRestartsAndGuardsStopIt) {
  fs::remove_all("small_run");
  const Outcome first = bubblebed_cli({"run", "--end_time", "0.004", "--checkpoint_interval", "0.002"});
  ASSERT_EQ(first.code, 0) << first.err;
  for (const char* f : {"case.toml", "diagnostics.csv", "checkpoint.bbck", "summary.txt"})
    EXPECT_TRUE(fs::exists(fs::path("small_run/run") / f)) << f;
  // the resolved case holds every parameter, defaults included
  const std::string toml = file_bytes("small_run/run/case.toml");
  for (const char* key : {"kernel_lambda = 1.12", "coupling = \"decoupled\"", "grid_nx = 4"})
    EXPECT_NE(toml.find(key), std::string::npos) << key;
  // 0.004 s at 1 ms: rows t = 0 .. 0.004
  std::ifstream diag("small_run/run/diagnostics.csv");
  std::string line;
  int rows = -1;
  while (std::getline(diag, line)) ++rows;
  EXPECT_EQ(rows, 5);

  // a second run into the same directory is refused
  const Outcome again = bubblebed_cli({"run", "--end_time", "0.004"});
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.err.find("--restart"), std::string::npos) << again.err;

  // restart to 0.006 s: the rows continue
  const Outcome more = bubblebed_cli({"run", "--restart", "--end_time", "0.006"});
  ASSERT_EQ(more.code, 0) << more.err;
  std::ifstream diag2("small_run/run/diagnostics.csv");
  rows = -1;
  while (std::getline(diag2, line)) ++rows;
  EXPECT_EQ(rows, 7);

  // restart with an inlet of 200 m/s: the gas CFL number exceeds 1 in the
  // first step; the run stops, names it, and keeps the checkpoint of 0.006 s
  const std::string before = file_bytes("small_run/run/checkpoint.bbck");
  const Outcome blow = bubblebed_cli(
      {"run", "--restart", "--accept_changes", "--end_time", "0.01", "--inlet_velocity", "200"});
  EXPECT_EQ(blow.code, 3);
  EXPECT_NE(blow.out.find("inlet_velocity = 200 takes effect (the run had 0.9)"), std::string::npos)
      << blow.out;
  for (const char* part : {"gas CFL number", "above 1", "t = 0.00605 s", "step 121", "is kept"})
    EXPECT_NE(blow.err.find(part), std::string::npos) << "\"" << blow.err << "\" lacks " << part;
  EXPECT_EQ(file_bytes("small_run/run/checkpoint.bbck"), before);

  // SIMPLER not converging is a guard too
  const Outcome simpler = bubblebed_cli({"run", "--restart", "--accept_changes", "--end_time", "0.01",
                                         "--gas_max_outer_iterations", "1", "--gas_mass_tolerance", "1e-14"});
  EXPECT_EQ(simpler.code, 3);
  EXPECT_NE(simpler.err.find("SIMPLER did not converge"), std::string::npos) << simpler.err;
}

TEST(RunCommand, BadRunOptionsAreRejected) {
  for (const auto& bad : std::vector<std::vector<std::string>>{
           {"run", "--coupling", "both"},
           {"run", "--end_time", "0"},
           {"run", "--grid_nx", "100"},
           {"run", "--local_porosity_interval", "0"},
           {"run", "--probe_height", "0.6"}}) {
    const Outcome o = bubblebed_cli(bad);
    EXPECT_EQ(o.code, 2) << bad[1];
    EXPECT_NE(o.err.find(bad[1].substr(2)), std::string::npos) << o.err;
  }
}

// A restart with another case would silently be another run. The
// checkpoint holds the case it was made with; a difference is refused,
// naming each key with both values, and nothing is written; end_time may
// change and takes effect.
// A run whose diagnostics have other columns (another version's): a
// restart would append rows that do not line up; refused, the file kept.
TEST(RunCommand, RestartRefusesDiagnosticsOfOtherColumns) {
  fs::remove_all("small_run");
  ASSERT_EQ(bubblebed_cli({"run", "--end_time", "0.002"}).code, 0);
  std::string diag = file_bytes("small_run/run/diagnostics.csv");
  const std::size_t at = diag.find(",bed_pressure_drop_Pa");
  ASSERT_NE(at, std::string::npos);
  diag.erase(at, 21);
  std::ofstream("small_run/run/diagnostics.csv", std::ios::binary) << diag;
  const Outcome o = bubblebed_cli({"run", "--restart", "--end_time", "0.004"});
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("has other columns than this bubblebed writes"), std::string::npos) << o.err;
  EXPECT_EQ(file_bytes("small_run/run/diagnostics.csv"), diag);
}

TEST(RunCommand, RestartRefusesAnotherCaseNamingTheKeys) {
  fs::remove_all("small_run");
  ASSERT_EQ(bubblebed_cli({"run", "--end_time", "0.002"}).code, 0);
  const std::string diag = file_bytes("small_run/run/diagnostics.csv");
  const std::string toml = file_bytes("small_run/run/case.toml");
  const Outcome other = bubblebed_cli({"run", "--restart", "--end_time", "0.004", "--cfd_dt",
                                       "2.5e-05", "--friction", "0.5"});
  EXPECT_EQ(other.code, 2);
  for (const char* part : {"the case given differs from the one the run was made with",
                           "cfd_dt = 2.5e-05 given, 5e-05 in the run",
                           "friction = 0.5 given, 0.3 in the run"})
    EXPECT_NE(other.err.find(part), std::string::npos) << other.err;
  EXPECT_EQ(other.err.find("end_time ="), std::string::npos) << other.err;
  EXPECT_EQ(file_bytes("small_run/run/diagnostics.csv"), diag);
  EXPECT_EQ(file_bytes("small_run/run/case.toml"), toml);
  // the run's case.toml edited afterwards, then given: refused the same way
  {
    std::string edited = toml;
    const std::size_t at = edited.find("kernel_lambda = 1.12");
    ASSERT_NE(at, std::string::npos);
    edited.replace(at, 20, "kernel_lambda = 1.5");
    std::ofstream("small_run/edited.toml") << edited;
  }
  const Outcome edited = bubblebed_cli({"run", "small_run/edited.toml", "--restart"});
  EXPECT_EQ(edited.code, 2);
  EXPECT_NE(edited.err.find("kernel_lambda = 1.5 given, 1.12 in the run"), std::string::npos)
      << edited.err;
  // end_time alone: continues, and says so
  const Outcome longer = bubblebed_cli({"run", "--restart", "--end_time", "0.003"});
  EXPECT_EQ(longer.code, 0) << longer.err;
  EXPECT_NE(longer.out.find("end_time = 0.003 takes effect (the run had 0.002)"), std::string::npos)
      << longer.out;
}

// An interrupt (Ctrl-C, SIGINT) or a SIGTERM (a batch system's stop, a
// shutdown) saves the state and exits with 130; the run continues with
// --restart. While the run lives, a second run into its directory is
// refused (a lock), naming the holder.
class Interrupt : public ::testing::TestWithParam<int> {};

TEST_P(Interrupt, SavesTheStateAndRestartContinues) {
  fs::remove_all("small_run");
  ASSERT_EQ(bubblebed_cli({"pack"}).code, 0);
  const pid_t child = spawn_small_run({"--end_time", "100"}, "/dev/null");
  ASSERT_GE(child, 0);
  // let it run a while, try a second run beside it, then interrupt it
  for (int k = 0; k < 100 && !fs::exists("small_run/run/diagnostics.csv"); ++k) usleep(50000);
  usleep(500000);
  const Outcome beside = bubblebed_cli({"run", "--restart", "--end_time", "100"});
  EXPECT_EQ(beside.code, 2);
  EXPECT_NE(beside.err.find("run_dir = small_run/run is in use by another bubblebed run (process " +
                            std::to_string(child) + ","),
            std::string::npos)
      << beside.err;
  kill(child, GetParam());
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  ASSERT_TRUE(fs::exists("small_run/run/checkpoint.bbck"));
  const Outcome more = bubblebed_cli({"run", "--restart", "--end_time", "0.002"});
  // the interrupted run got past 2 ms or not: either it continues or it is
  // already there; both end in a complete run directory with exit 0
  EXPECT_EQ(more.code, 0) << more.err;
}

INSTANTIATE_TEST_SUITE_P(SigintAndSigterm, Interrupt, ::testing::Values(SIGINT, SIGTERM));

// A disk that fills up mid-run. The run, in a process of its own
// under a file-size limit of 96 KiB (RLIMIT_FSIZE: every write past it
// fails, as on a full disk, without privileges), stops when diagnostics.csv
// reaches it: a clear error naming the file, exit 4; the last checkpoint
// reads back (checksum included) and both .pvd files are complete XML
// naming only files that exist; the run continues with --restart.
TEST(RunCommand, AFullDiskStopsTheRunAndKeepsTheCheckpointAndSeries) {
  fs::remove_all("small_run");
  ASSERT_EQ(bubblebed_cli({"pack"}).code, 0);
  const pid_t child = spawn_small_run({"--end_time", "20", "--checkpoint_interval", "0.02",
                                       "--output_interval", "0.01", "--frame_interval", "0"},
                                      "small_run/full_disk_err.txt",
                                      96 * 1024);  // the checkpoint: 60 KB
  ASSERT_GE(child, 0);
  int status = 0;
  waitpid(child, &status, 0);
  const std::string said = file_bytes("small_run/full_disk_err.txt");
  ASSERT_TRUE(WIFEXITED(status)) << said;
  EXPECT_EQ(WEXITSTATUS(status), 4) << said;
  for (const char* part : {"cannot write diagnostics small_run/run/diagnostics.csv: File too large",
                           "the last checkpoint small_run/run/checkpoint.bbck is kept"})
    EXPECT_NE(said.find(part), std::string::npos) << said;
  const CheckpointInfo kept = read_checkpoint_info("small_run/run/checkpoint.bbck");
  EXPECT_GT(kept.header.time, 0.0);
  for (const char* pvd : {"small_run/run/particles.pvd", "small_run/run/fields.pvd"}) {
    const auto entries = render::read_pvd(pvd);
    EXPECT_GT(entries.size(), 5u) << pvd;
    for (const auto& e : entries) EXPECT_TRUE(fs::exists(fs::path("small_run/run") / e.file)) << e.file;
  }
  const Outcome more = bubblebed_cli(
      {"run", "--restart", "--end_time", std::to_string(kept.header.time + 0.01), "--checkpoint_interval", "0.02",
       "--output_interval", "0.01", "--frame_interval", "0"});
  EXPECT_EQ(more.code, 0) << more.err;
}

// A run with a plenum (its pressure part of the checkpoint) restarted
// midway equals the uninterrupted run: the diagnostics, the plenum's
// pressure among them, agree to the last digit but the wall times.
TEST(RunCommand, APlenumRunRestartedEqualsTheUninterruptedOne) {
  fs::remove_all("small_run");
  const std::vector<std::string> base = {"run", "--plenum_volume", "1e-3",
                                         "--distributor_resistance", "210",
                                         "--checkpoint_interval", "0.01"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = base;
    a.insert(a.end(), extra.begin(), extra.end());
    return bubblebed_cli(a);
  };
  // the rows without their last four columns, the wall times
  auto measured = [] {
    std::istringstream rows(file_bytes("small_run/run/diagnostics.csv"));
    std::string out;
    for (std::string line; std::getline(rows, line);) {
      std::size_t cut = line.size();
      for (int k = 0; k < 4; ++k) cut = line.rfind(',', cut - 1);
      out += line.substr(0, cut) + "\n";
    }
    return out;
  };
  ASSERT_EQ(with({"--end_time", "0.04"}).code, 0);
  const std::string whole = measured();
  EXPECT_NE(whole.find("plenum_pressure_Pa"), std::string::npos);
  fs::remove_all("small_run/run");
  ASSERT_EQ(with({"--end_time", "0.02"}).code, 0);
  const Outcome rest = with({"--restart", "--end_time", "0.04"});
  ASSERT_EQ(rest.code, 0) << rest.err;
  EXPECT_EQ(measured(), whole);
}

// bubbles.csv: the censuses continue across a restart as if the run had not
// stopped (the bubbles of the restart's census keep their ids).
TEST(RunCommand, BubbleCensusesContinueAcrossARestart) {
  fs::remove_all("small_run");
  const std::vector<std::string> base = {"run", "--inlet_velocity", "1.2", "--checkpoint_interval",
                                         "0.1"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = base;
    a.insert(a.end(), extra.begin(), extra.end());
    return bubblebed_cli(a);
  };
  ASSERT_EQ(with({"--end_time", "0.3"}).code, 0);
  const std::string whole = file_bytes("small_run/run/bubbles.csv");
  fs::remove_all("small_run/run");
  ASSERT_EQ(with({"--end_time", "0.15"}).code, 0);
  const Outcome rest = with({"--restart", "--end_time", "0.3"});
  ASSERT_EQ(rest.code, 0) << rest.err;
  EXPECT_EQ(file_bytes("small_run/run/bubbles.csv"), whole);
  // the bed bubbles: some bubble is seen on both sides of t = 0.15 s
  std::istringstream rows(whole);
  std::string line;
  std::getline(rows, line);
  std::set<long> before, across;
  while (std::getline(rows, line)) {
    const double t = std::stod(line);
    const long id = std::stol(line.substr(line.find(',') + 1));
    if (t <= 0.15) before.insert(id);
    else if (before.count(id)) across.insert(id);
  }
  EXPECT_FALSE(across.empty()) << whole.substr(0, 2000);

  // a restart between two censuses (0.1525 s): the bubble of 0.15 s keeps its id
  fs::remove_all("small_run/run");
  ASSERT_EQ(with({"--end_time", "0.1525"}).code, 0);
  ASSERT_EQ(with({"--restart", "--end_time", "0.3"}).code, 0);
  std::istringstream again(file_bytes("small_run/run/bubbles.csv"));
  std::getline(again, line);
  std::set<long> at_015, at_016;
  while (std::getline(again, line)) {
    const double t = std::stod(line);
    const long id = std::stol(line.substr(line.find(',') + 1));
    if (std::abs(t - 0.15) < 1e-9) at_015.insert(id);
    if (std::abs(t - 0.16) < 1e-9) at_016.insert(id);
  }
  ASSERT_FALSE(at_015.empty());
  EXPECT_EQ(at_015, at_016);  // the same bubble on both sides of the restart
}

// A packed bed serves only the case it was packed with: a run whose keys
// that change the packing (the key table's) differ from the pack file's is
// refused, naming each, and nothing is written; another --pack_file packs
// afresh.
TEST(RunCommand, APackFileOfAnotherPackingIsRefusedNamingTheKeys) {
  fs::remove_all("small_run");
  ASSERT_EQ(bubblebed_cli({"pack"}).code, 0);
  const Outcome other = bubblebed_cli({"run", "--end_time", "0.002", "--pack_seed", "2"});
  EXPECT_EQ(other.code, exit_status(ExitCode::bad_input));
  for (const char* part : {"pack_file = small_run/packed.bbck holds a bed packed with another case",
                           "pack_seed = 1 in it, 2 in the case", "Give another --pack_file"})
    EXPECT_NE(other.err.find(part), std::string::npos) << other.err;
  EXPECT_FALSE(fs::exists("small_run/run")) << "the refused run left its directory";
  // a key that keeps the packing (the inlet) takes the same bed
  EXPECT_EQ(bubblebed_cli({"run", "--end_time", "0.002", "--inlet_velocity", "0.5"}).code, 0);
}

// A run that replaces another (--overwrite) leaves nothing of it, the
// series' .pvd files included: a new run without series has none.
TEST(RunCommand, OverwriteLeavesNothingOfTheRunItReplaces) {
  fs::remove_all("small_run");
  ASSERT_EQ(bubblebed_cli({"run", "--end_time", "0.004", "--output_interval", "0.002",
                           "--frame_interval", "0"})
                .code,
            0);
  ASSERT_TRUE(fs::exists("small_run/run/particles.pvd"));
  ASSERT_EQ(bubblebed_cli({"run", "--overwrite", "--end_time", "0.002", "--output_interval", "0",
                           "--frame_interval", "0"})
                .code,
            0);
  for (const char* gone : {"particles.pvd", "fields.pvd", "particles", "fields", "open_in_paraview.py"})
    EXPECT_FALSE(fs::exists(fs::path("small_run/run") / gone)) << gone;
  // and `render` of a run without series is bad input, said
  const Outcome render = cli({"render", "small_run/run"});
  EXPECT_EQ(render.code, exit_status(ExitCode::bad_input)) << render.err;
  EXPECT_NE(render.err.find("no saved series in small_run/run"), std::string::npos) << render.err;
}

// --live: live.html and a state that names the last frame and says the run
// finished; a restart without --live removes them (they would show a run
// that has ended), an overwrite too.
TEST(RunCommand, LiveWritesThePageAndItsStateARestartWithoutItRemovesThem) {
  fs::remove_all("small_run");
  const std::vector<std::string> frames = {"--output_interval", "0", "--frame_interval", "0.002",
                                           "--frame_width", "64", "--frame_height", "64",
                                           "--movie_fps", "0"};
  std::vector<std::string> args = {"run", "--live", "--end_time", "0.004"};
  args.insert(args.end(), frames.begin(), frames.end());
  const Outcome live = bubblebed_cli(args);
  ASSERT_EQ(live.code, 0) << live.err;
  EXPECT_NE(live.out.find("run: watch it live: open file://" +
                          fs::absolute("small_run/run/live.html").string() + " in a browser\n"),
            std::string::npos)
      << live.out;
  EXPECT_NE(file_text("small_run/run/live.html").find("live_state.js?poll="), std::string::npos);
  const std::string state = file_text("small_run/run/live_state.js");
  EXPECT_NE(state.find("\"state\": \"finished\", \"message\": \"The run has finished at t = 0.004 s.\""),
            std::string::npos)
      << state;
  EXPECT_NE(state.find("\"frames\": [\"frames/combined_000002.png\"]"), std::string::npos) << state;
  EXPECT_NE(state.find("\"column\": \"pressure_45mm_Pa\""), std::string::npos) << state;

  args = {"run", "--restart", "--end_time", "0.006"};
  args.insert(args.end(), frames.begin(), frames.end());
  ASSERT_EQ(bubblebed_cli(args).code, 0);
  EXPECT_FALSE(fs::exists("small_run/run/live.html"));
  EXPECT_FALSE(fs::exists("small_run/run/live_state.js"));

  args = {"run", "--restart", "--live", "--end_time", "0.008"};
  args.insert(args.end(), frames.begin(), frames.end());
  ASSERT_EQ(bubblebed_cli(args).code, 0);
  EXPECT_NE(file_text("small_run/run/live_state.js").find("\"points\": [0,"), std::string::npos)
      << "a restart's traces start at the run's start";
  args = {"run", "--overwrite", "--end_time", "0.002", "--frame_interval", "0"};
  ASSERT_EQ(bubblebed_cli(args).code, 0);
  EXPECT_FALSE(fs::exists("small_run/run/live.html"));
  EXPECT_FALSE(fs::exists("small_run/run/live_state.js"));
}

// The sphere mode end to end: 150 spheres between the plates pack, run and
// restart; their series keeps them between the plates; the commands that
// take discs only refuse the case, naming the key.
TEST(RunCommand, SpheresBetweenThePlatesPackRunAndRestart) {
  fs::remove_all("sphere_run");
  const std::vector<std::string> spheres = {
      "--particles", "spheres", "--particle_count", "150", "--domain_width", "0.02",
      "--grid_nx", "4", "--pack_fill_fraction", "0.3", "--pack_file", "sphere_run/packed.bbck",
      "--run_dir", "sphere_run/run", "--threads", "1", "--output_interval", "0.002"};
  const auto with = [&](std::vector<std::string> args) {
    args.insert(args.end(), spheres.begin(), spheres.end());
    return cli(args);
  };
  const Outcome first = with({"run", "--end_time", "0.004"});
  ASSERT_EQ(first.code, 0) << first.err;
  EXPECT_NE(first.out.find("inserted 150 spheres between the plates"), std::string::npos)
      << first.out;
  EXPECT_NE(first.out.find("depth 8 mm, the plates' gap"), std::string::npos) << first.out;
  const Outcome more = with({"run", "--restart", "--end_time", "0.006"});
  ASSERT_EQ(more.code, 0) << more.err;
  std::ifstream diag("sphere_run/run/diagnostics.csv");
  std::string line;
  int rows = -1;
  while (std::getline(diag, line)) ++rows;
  EXPECT_EQ(rows, 7);
  const render::ParticleData p = render::load_particles("sphere_run/run/particles/particles_000003.vtu");
  ASSERT_EQ(p.x.size(), 150u);
  ASSERT_EQ(p.z.size(), 150u);
  for (double z : p.z) {
    EXPECT_GT(z, 0.0);
    EXPECT_LT(z, 0.008);
  }
  const Outcome study = with({"study", "fluidization"});
  EXPECT_EQ(study.code, 2);
  EXPECT_NE(study.err.find("particles = \"spheres\": this command takes the discs"),
            std::string::npos)
      << study.err;
}
