// The help a newcomer meets: an unknown command or option finds the nearest
// one, `bubblebed help [COMMAND]` and `--version` work, and the program's
// help lists the commands first, then examples, then the options by the
// case file's sections; `help run` lists every file a run writes.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "tests/app/cli_outcome.hpp"

using namespace bubblebed;

namespace {

void expect_refused(const std::vector<std::string>& args, const std::vector<std::string>& parts) {
  const Outcome o = cli(args);
  EXPECT_EQ(o.code, exit_status(ExitCode::bad_input)) << o.err;
  EXPECT_TRUE(o.out.empty()) << o.out;
  for (const auto& part : parts)
    EXPECT_NE(o.err.find(part), std::string::npos) << "\"" << o.err << "\" lacks \"" << part << "\"";
}

}  // namespace

TEST(Help, AnUnknownCommandIsRefusedWithTheNearestAndTheList) {
  const std::string list = "the commands: pack, run, analyze, render, case, sweep, summarize, study";
  expect_refused({"runn"}, {"error: unknown command 'runn' (did you mean 'run'?)", list});
  expect_refused({"analyse", "out/run"}, {"unknown command 'analyse' (did you mean 'analyze'?)"});
  expect_refused({"--inlet_velocity", "1.2", "rnu"}, {"unknown command 'rnu' (did you mean 'run'?)"});
  expect_refused({"frobnicate"}, {"unknown command 'frobnicate'; " + list});
  expect_refused({}, {"error: a command is required; " + list});
  expect_refused({"help", "stdy"}, {"unknown command 'stdy' (did you mean 'study'?)"});
  expect_refused({"help", "study", "acuracy"},
                 {"unknown command 'acuracy' (did you mean 'accuracy'?); the commands: "
                  "fluidization, accuracy"});
}

TEST(Help, AMisspeltOptionIsRefusedWithTheNearestForItsCommand) {
  expect_refused({"run", "--inlet_velocty", "1.0"},
                 {"error: unknown option --inlet_velocty (did you mean --inlet_velocity?) for "
                  "`run`; `bubblebed help run` lists the options"});
  expect_refused({"run", "--restrat"}, {"unknown option --restrat (did you mean --restart?)"});
  expect_refused({"study", "accuracy", "--horizon", "0.01"},
                 {"unknown option --horizon (did you mean --horizons?) for `study accuracy`; "
                  "`bubblebed help study accuracy`"});
  expect_refused({"--inlet_velocty", "1", "run"}, {"unknown option --inlet_velocty (did you mean"});
  expect_refused({"run", "1.0", "2.0"}, {"error: unexpected arguments '1.0 2.0'; `bubblebed help run`"});
}

TEST(Help, TheProgramsHelpListsTheCommandsFirstThenExamplesThenTheOptionsBySection) {
  const Outcome help = cli({"help"});
  ASSERT_EQ(help.code, 0) << help.err;
  EXPECT_EQ(cli({"--help"}).out, help.out);
  const std::string& h = help.out;
  const std::size_t usage = h.find("Usage: bubblebed COMMAND [CASE.toml] [OPTIONS]"),
                    commands = h.find("\nCommands:\n"), examples = h.find("\nExamples:\n"),
                    bed = h.find("Case keys [bed]:"), gas = h.find("Case keys [gas]:"),
                    codes = h.find("Exit codes:");
  for (std::size_t at : {usage, commands, examples, bed, gas, codes}) ASSERT_NE(at, std::string::npos) << h;
  EXPECT_LT(usage, commands);
  EXPECT_LT(commands, examples);
  EXPECT_LT(examples, bed);
  EXPECT_LT(bed, gas);
  EXPECT_LT(gas, codes);
  // each command on one line: the line after a command's is the next command's
  std::istringstream lines(h.substr(commands + 11, examples - commands - 11));
  int n = 0;
  for (std::string line; std::getline(lines, line) && !line.empty(); ++n) {
    EXPECT_EQ(line.rfind("  ", 0), 0u) << line;
    EXPECT_NE(line[2], ' ') << "a command's line runs on: " << line;
    EXPECT_LE(line.size(), 110u) << line;
  }
  EXPECT_EQ(n, 10) << "pack run analyze render case sweep summarize study stress bench";
  EXPECT_NE(h.find("  bubblebed help run "), std::string::npos);
}

TEST(Help, ACommandsHelpNamesTheProgramAndRunsHelpListsWhatARunWrites) {
  const Outcome run = cli({"help", "run"});
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(cli({"run", "--help"}).out, run.out);
  EXPECT_NE(run.out.find("Usage: bubblebed run [CASE.toml] [OPTIONS]"), std::string::npos) << run.out;
  for (const char* file :
       {"case.toml", "diagnostics.csv", "bubbles.csv", "checkpoint.bbck", "summary.txt",
        "particles.pvd", "fields.pvd", "open_in_paraview.py", "frames/", ".mp4", ".gif",
        "live.html", "--live", "stopped.txt", ".bubblebed.lock", "bubblebed analyze RUN_DIR"})
    EXPECT_NE(run.out.find(file), std::string::npos) << file;
  const Outcome nested = cli({"help", "study", "accuracy"});
  ASSERT_EQ(nested.code, 0);
  EXPECT_NE(nested.out.find("Usage: bubblebed study accuracy [CASE.toml] [OPTIONS]"),
            std::string::npos)
      << nested.out;
}

TEST(Help, VersionNamesTheBuild) {
  const Outcome v = cli({"--version"});
  ASSERT_EQ(v.code, 0) << v.err;
  EXPECT_EQ(v.out.rfind("bubblebed " BUBBLEBED_VERSION "\n", 0), 0u) << v.out;
  for (const char* part : {"commit:", "compiler:", "VTK 9.", "Eigen 3.", "CLI11 2."})
    EXPECT_NE(v.out.find(part), std::string::npos) << part << " in " << v.out;
}
