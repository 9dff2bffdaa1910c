// The inlet schedule (solver/gas/inlet_schedule.hpp): U t / T up to the
// ramp time T, then U; T = 0 is the paper's inlet, switched on at t = 0.
// A jet: the faces' means integrate to the profile's mass flow exactly.
#include <gtest/gtest.h>

#include "solver/gas/inlet_schedule.hpp"

namespace bubblebed {
namespace {

TEST(InletSchedule, RisesLinearlyThenHolds) {
  const InletSchedule ramp{2.0, 0.5};
  EXPECT_DOUBLE_EQ(ramp.at(0.0), 0.0);
  EXPECT_DOUBLE_EQ(ramp.at(0.125), 0.5);
  EXPECT_DOUBLE_EQ(ramp.at(0.5), 2.0);
  EXPECT_DOUBLE_EQ(ramp.at(3.0), 2.0);
  EXPECT_DOUBLE_EQ(ramp.at(-1.0), 0.0);  // before the start: closed
}

TEST(InletSchedule, WithoutARampItIsOnFromTheStart) {
  const InletSchedule on{2.0, 0.0};
  EXPECT_DOUBLE_EQ(on.at(0.0), 2.0);
  EXPECT_DOUBLE_EQ(on.at(1e-9), 2.0);
}

InletSchedule jet(double background, double width, double velocity, double ramp = 0.0) {
  return {background, ramp, InletProfile::Jet, width, velocity};
}

TEST(InletSchedule, AJetsFacesCarryItsSlotsFlowWhereverTheSlotCutsThem) {
  const double W = 0.06;  // m
  for (int nx : {5, 13, 20})
    for (double slot : {0.004, 0.0061, 0.03, W}) {
      const InletSchedule in = jet(0.3, slot, 6.0);
      const double dx = W / nx;
      double flow = 0.0;  // m2/s per unit depth
      for (int i = 0; i < nx; ++i) flow += in.over_face(1.0, i * dx, (i + 1) * dx, W) * dx;
      const double exact = 0.3 * (W - slot) + 6.0 * slot;
      EXPECT_NEAR(flow, exact, 1e-12 * exact) << nx << " cells, slot " << slot;
      EXPECT_NEAR(in.mean(W) * W, exact, 1e-12 * exact);
    }
}

TEST(InletSchedule, AJetIsItsVelocityInsideTheSlotAndTheBackgroundOutside) {
  const InletSchedule in = jet(0.3, 0.02, 6.0, 0.5);
  const double W = 0.06;
  EXPECT_DOUBLE_EQ(in.over_face(1.0, 0.029, 0.031, W), 6.0);  // inside the slot [0.02, 0.04]
  EXPECT_DOUBLE_EQ(in.over_face(1.0, 0.0, 0.01, W), 0.3);     // beside it
  EXPECT_DOUBLE_EQ(in.over_face(1.0, 0.015, 0.025, W), 0.5 * (0.3 + 6.0));  // half in
  EXPECT_DOUBLE_EQ(in.over_face(0.25, 0.029, 0.031, W), 3.0);  // half way up the ramp
  EXPECT_DOUBLE_EQ(in.peak(), 6.0);
}

TEST(InletSchedule, AUniformInletIsTheSameOnEveryFace) {
  const InletSchedule in{0.9, 0.0};
  EXPECT_DOUBLE_EQ(in.over_face(1.0, 0.0, 0.0045, 0.09), 0.9);
  EXPECT_DOUBLE_EQ(in.mean(0.09), 0.9);
}

}  // namespace
}  // namespace bubblebed
