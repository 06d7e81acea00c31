// The body force as Params gives it to the solver (engine/params.h, engine/momentum.h): its ramp
// in time, and what each phase feels in the buoyancy and the full forms.
#include <gtest/gtest.h>

#include "support/test_cases.h"

namespace droplab {
namespace {

TEST(Gravity, RampsLinearlyThenHolds) {
  Params p = test::WaterOil(5e-6);
  p.gravity = Vec2(1000, -10);
  EXPECT_EQ(p.GravityAt(1.0), Vec2(1000, -10));  // no ramp
  p.gravity_ramp_to.x() = 3000;                  // y left NaN: keeps -10
  p.gravity_ramp_start = 1e-3;
  p.gravity_ramp_end = 2e-3;
  EXPECT_EQ(p.GravityAt(0.5e-3), Vec2(1000, -10));
  EXPECT_EQ(p.GravityAt(1.5e-3), Vec2(2000, -10));
  EXPECT_EQ(p.GravityAt(2e-3), Vec2(3000, -10));
  EXPECT_EQ(p.GravityAt(5e-3), Vec2(3000, -10));
  p.gravity_ramp_end = p.gravity_ramp_start;  // a step
  EXPECT_EQ(p.GravityAt(1e-3 - 1e-12), Vec2(1000, -10));
  EXPECT_EQ(p.GravityAt(1e-3), Vec2(3000, -10));
}

TEST(Gravity, BuoyancyFormLeavesTheSurroundingPhaseWithoutABodyForce) {
  Params p = test::WaterOil(5e-6);  // water 0, oil 1 (main)
  p.gravity = Vec2(0, -9.81);
  for (WallSpec& w : p.walls) w.present = true;
  ASSERT_TRUE(p.ClosedBox());
  EXPECT_TRUE(p.BuoyancyForm());
  EXPECT_EQ(p.HydrostaticReferenceDensity(), test::kWaterRho);
  EXPECT_EQ(p.BodyAcceleration(0, 0), Vec2(0, 0));
  // The oil, lighter, rises: (1 - 1000 / 819) g.
  EXPECT_NEAR(p.BodyAcceleration(1, 0).y(), 9.81 * (1000.0 / 819 - 1), 1e-12);
  // An open top is a free surface: the full form there, every particle g.
  p.walls[kTop].present = false;
  EXPECT_FALSE(p.BuoyancyForm());
  EXPECT_EQ(p.BodyAcceleration(0, 0), Vec2(0, -9.81));
  p.walls[kTop].present = true;
  p.gravity_form = GravityForm::kFull;
  EXPECT_EQ(p.BodyAcceleration(1, 0), Vec2(0, -9.81));
}

}  // namespace
}  // namespace droplab
