// The case library (cases/*.toml, docs/gallery/): every scene's header
// says what it shows, what to expect and its run time; the classroom
// sweeps are the classroom bed; and each scene, packed from its own case
// file and run for its first 0.3 s, does what its header says: the fixed
// bed below U_mf rests and carries part of its weight, the jet lifts the
// bed above its slot, the bubbling and slugging beds fluidize.
#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <string>

#include "app/case/case_file.hpp"
#include "solver/config/case_keys.hpp"
#include "solver/dem/dem.hpp"
#include "solver/run/fluidization_curve.hpp"
#include "solver/run/module_parameters.hpp"
#include "solver/run/packing.hpp"
#include "solver/run/simulation.hpp"
#include "tests/app/cli_outcome.hpp"

namespace bubblebed {
namespace {

const std::string kCases = std::string(BUBBLEBED_SOURCE_DIR) + "/cases/";
const char* const kScenes[] = {"classroom", "spout", "slugging", "fixed_bed"};

Case scene(const std::string& name) { return read_case_file(kCases + name + ".toml").c; }

// The scene packed as `bubblebed pack` packs it, then run for t_s [s].
Simulation run_scene(const Case& c, double t_s) {
  omp_set_num_threads(c.threads);  // as `bubblebed run` sets them (every scene: 1)
  const ModuleParameters m = module_parameters(c);
  Particles p = insert_random(m.packing);
  Dem dem(m.dem, p.size());
  settle(m.packing, dem, p, nullptr);
  Simulation sim(m, p);
  while (sim.time() < t_s - 0.5 * c.cfd_dt) sim.step();
  return sim;
}

double pressure_over_weight(const Simulation& sim, const Case& c) {
  return bed_pressure_drop(sim) / buoyant_weight_per_area(module_parameters(c));
}

// m/s, the mean vertical velocity of the particles with |x - W/2| below
// (inside) or above (outside) half_width [m].
double mean_vy(const Particles& p, double width, double half_width, bool inside) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < p.size(); ++k)
    if ((std::fabs(p.x[k] - 0.5 * width) < half_width) == inside) {
      sum += p.vy[k];
      ++n;
    }
  return n > 0 ? sum / n : NAN;
}

TEST(CaseLibrary, EverySceneSaysWhatItShowsWhatToExpectAndItsRunTime) {
  for (const char* name : kScenes) {
    const std::string text = file_text(kCases + name + ".toml");
    for (const char* part : {"What it shows:", "Expected:", "Run time:", "bubblebed run cases/"})
      EXPECT_NE(text.find(part), std::string::npos) << name << ": no '" << part << "'";
    EXPECT_EQ(text.find("RUNTIME"), std::string::npos) << name << ": its run time not measured";
    EXPECT_NO_THROW(scene(name).validate()) << name;
  }
}

// The exercises' classroom sweeps are the classroom bed: every key is the
// classroom case's but the run's section and outputs, the pack file (a
// sweep packs into its own directory) and the step order. A sweep runs two
// runs of one thread at a time, and on one thread the overlapped order
// gains nothing, so the sweeps keep the paper's sequential one (the two
// orders give the same classroom bed within the seeds' spread,
// docs/performance.md).
TEST(CaseLibrary, TheClassroomSweepsAreTheClassroomBed) {
  const Case bed = scene("classroom");
  for (const char* sweep : {"classroom_onset", "classroom_lambda", "classroom_schemes"}) {
    const Case c = read_case_file(kCases + "exercises/" + sweep + ".toml", {"sweep"}).c;
    EXPECT_EQ(c.threads, 1) << sweep;
    for (const CaseKey& k : case_keys()) {
      if (k.section == Section::output || k.section == Section::frames ||
          k.section == Section::run || std::string(k.name) == "pack_file" ||
          std::string(k.name) == "step_order")
        continue;
      EXPECT_EQ(key_value_text(k, c), key_value_text(k, bed)) << sweep << ": " << k.name;
    }
  }
}

// Below U_mf the gas's drag carries part of the weight and the contacts
// the rest: the pressure drop stays below the fluidized bed's (about 0.9 of
// the weight in this model, exercise 1), the bed at rest at its height.
TEST(CaseLibrary, TheFixedBedRestsAndCarriesPartOfItsWeight) {
  const Case c = scene("fixed_bed");
  ASSERT_LT(c.inlet_velocity, 0.5);  // below Wen & Yu's U_mf of 0.51 m/s
  const Simulation sim = run_scene(c, 0.3);
  const double ratio = pressure_over_weight(sim, c);
  EXPECT_GT(ratio, 0.1);
  EXPECT_LT(ratio, 0.6);
  const Particles& p = sim.particles();
  double fastest = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k)
    fastest = std::max(fastest, std::hypot(p.vx[k], p.vy[k]));
  EXPECT_LT(fastest, 0.01) << "m/s: a fixed bed's particles rest";
}

// The jet's slot drives the particles above it up; beside it, where the
// gas is below U_mf, they move down to it (the spout's circulation).
TEST(CaseLibrary, TheSpoutsJetLiftsTheBedAboveItsSlot) {
  const Case c = scene("spout");
  ASSERT_EQ(c.inlet_profile, "jet");
  const Simulation sim = run_scene(c, 0.3);
  const double above = mean_vy(sim.particles(), c.domain_width, 0.5 * c.jet_width, true);
  const double beside = mean_vy(sim.particles(), c.domain_width, 2.0 * c.jet_width, false);
  EXPECT_GT(above, 0.05) << "m/s";
  EXPECT_LT(beside, 0.0) << "m/s";
}

// Above U_mf the gas carries the bed: the pressure drop near the weight.
TEST(CaseLibrary, TheBubblingAndSluggingBedsFluidize) {
  for (const char* name : {"classroom", "slugging"}) {
    const Case c = scene(name);
    const Simulation sim = run_scene(c, 0.3);
    const double ratio = pressure_over_weight(sim, c);
    EXPECT_GT(ratio, 0.7) << name;
    EXPECT_LT(ratio, 1.2) << name;
  }
}

}  // namespace
}  // namespace bubblebed
