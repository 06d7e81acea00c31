// The four step limits of engine/time_step.h, computed by hand for one moving particle.
#include "engine/time_step.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace droplab {
namespace {

Params OnePhase() {
  Params p;
  p.dx = 1e-5;  // h = 1.5e-5
  p.sound_speed = 10;
  p.sigma = 0.05;
  p.phases.push_back(Phase{});
  p.phases[0].rest_density = 1000;
  p.phases[0].viscosity = 1e-3;
  return p;
}

State Moving(double speed, double accel) {
  State s;
  s.Resize(2, 2);
  s.vel[1] = Vec2(0, speed);
  s.accel[0] = Vec2(accel, 0);
  return s;
}

TEST(StepLimits, EachLimitIsItsFormula) {
  const Params p = OnePhase();
  const double h = 1.5e-5;
  const StepLimits l = ComputeStepLimits(p, Moving(2, 4e3));
  EXPECT_DOUBLE_EQ(l.acoustic, 0.4 * h / (10 + 2));
  EXPECT_DOUBLE_EQ(l.force, 0.25 * std::sqrt(h / 4e3));
  EXPECT_DOUBLE_EQ(l.capillary, 0.25 * std::sqrt(1000 * h * h * h / (2 * std::numbers::pi * 0.05)));
  EXPECT_DOUBLE_EQ(l.viscous, 0.125 * h * h / 1e-6);
  EXPECT_EQ(l.Min(), l.acoustic);
  EXPECT_STREQ(l.Limiting(), "acoustic");
}

TEST(StepLimits, TheAcousticNumberIsTheCases) {
  Params p = OnePhase();
  p.acoustic_cfl = 0.25;
  EXPECT_DOUBLE_EQ(ComputeStepLimits(p, Moving(2, 0)).acoustic, 0.25 * 1.5e-5 / 12);
}

TEST(StepLimits, NoAccelerationAndNoTensionLeaveThoseLimitsOpen) {
  Params p = OnePhase();
  p.sigma = 0;
  const StepLimits l = ComputeStepLimits(p, Moving(0, 0));
  EXPECT_TRUE(std::isinf(l.force));
  EXPECT_TRUE(std::isinf(l.capillary));
  EXPECT_DOUBLE_EQ(l.acoustic, 0.4 * 1.5e-5 / 10);
}

}  // namespace
}  // namespace droplab
