// A writer process killed with SIGKILL at an arbitrary moment leaves a .pvd
// that is valid XML, with increasing times, naming only files that exist
// and that VTK reads completely.
//
// The writer is this test executable re-run (fork + exec of
// /proc/self/exe) with BUBBLEBED_KILL_TEST_DIR set: a static initializer
// sees the variable before main() and writes particle outputs in a loop
// until killed. exec gives the writer a fresh process (no inherited VTK or
// OSMesa threads).
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLUnstructuredGridReader.h>

#include "render/series_writer.hpp"
#include "tests/render/render_test_support.hpp"

namespace fs = std::filesystem;
using namespace bubblebed::render;

namespace {

constexpr const char* kDirVariable = "BUBBLEBED_KILL_TEST_DIR";
constexpr std::size_t kParticles = 40000;  // ~1.5 MB a file: a kill often lands mid-file

[[noreturn]] void write_forever(const char* dir) {
  std::vector<double> x(kParticles), y(kParticles), v(kParticles);
  for (std::size_t i = 0; i < kParticles; ++i) {
    x[i] = 0.09 * (i % 97) / 97.0;
    y[i] = 0.5 * i / kParticles;
    v[i] = 0.001 * i;
  }
  SeriesWriter writer(dir, "particles");
  for (long k = 1;; ++k) {
    ParticleFrame f{1e-3 * k, kParticles, 1.5e-3, 0.09, 0.5, x.data(), y.data(), v.data(),
                    v.data()};
    writer.write(f);
  }
}

const bool kWriterChild = [] {
  if (const char* dir = std::getenv(kDirVariable)) write_forever(dir);
  return false;
}();

pid_t start_writer(const fs::path& dir) {
  const pid_t pid = fork();
  if (pid == 0) {
    setenv(kDirVariable, dir.c_str(), 1);
    execl("/proc/self/exe", "bubblebed_render_tests", static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

// Entries of the .pvd; every one checked.
std::size_t check_collection(const fs::path& dir) {
  const fs::path pvd = dir / "particles.pvd";
  if (!fs::exists(pvd)) return 0;  // killed before the first output
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(pvd.c_str());
  EXPECT_EQ(parser->Parse(), 1) << "invalid XML in " << pvd;
  vtkXMLDataElement* collection =
      parser->GetRootElement() ? parser->GetRootElement()->FindNestedElementWithName("Collection")
                               : nullptr;
  if (!collection) {
    ADD_FAILURE() << "no Collection in " << pvd;
    return 0;
  }
  double last = -1.0;
  for (int i = 0; i < collection->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* e = collection->GetNestedElement(i);
    const double t = std::stod(e->GetAttribute("timestep"));
    EXPECT_GT(t, last);
    last = t;
    const fs::path file = dir / e->GetAttribute("file");
    EXPECT_TRUE(fs::exists(file)) << file;
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName(file.c_str());
    reader->Update();
    EXPECT_EQ(reader->GetErrorCode(), 0) << file;
    EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), static_cast<vtkIdType>(kParticles))
        << file;
  }
  return collection->GetNumberOfNestedElements();
}

}  // namespace

TEST(SeriesWriterKill, PvdStaysValidWhenTheWriterIsKilled) {
  // seeded: the same five delays in every run (a kill may still land at
  // any point of the writer's progress on a loaded machine)
  std::mt19937 rng(20261215);
  std::uniform_int_distribution<int> delay_ms(150, 900);
  int killed_mid_file = 0;
  for (int round = 0; round < 5; ++round) {
    const fs::path dir =
        bubblebed::render::test::fresh_dir("series_kill_" + std::to_string(round));
    const pid_t pid = start_writer(dir);
    ASSERT_GT(pid, 0);
    const int wait = delay_ms(rng);
    std::this_thread::sleep_for(std::chrono::milliseconds(wait));
    ASSERT_EQ(kill(pid, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the writer exited by itself, status " << status;
    // a kill before the writer made particles/ (a slow start on a loaded
    // machine) is a valid outcome: no .pvd, nothing listed
    bool partial = false;
    if (fs::exists(dir / "particles"))
      for (const auto& f : fs::directory_iterator(dir / "particles"))
        partial = partial || f.path().extension() == ".tmp";
    killed_mid_file += partial;
    const std::size_t entries = check_collection(dir);
    std::printf("kill after %d ms: %zu complete outputs listed%s\n", wait, entries,
                partial ? ", a partial .tmp file left unlisted" : "");
  }
  std::printf("%d of 5 kills landed while a data file was being written\n", killed_mid_file);
}
