// A body force that presses the drop on the floor, as a user sets it (gravity.y on the wetting
// case, Bond number 0.5): it settles to the 2D Young-Laplace shape of its area on 1 and on 2
// threads alike, no particle entering a wall (before the buoyancy form it lifted the water off the
// floor: momentum.h).
#include <gtest/gtest.h>

#include "support/pinned.h"

namespace droplab {
namespace {

TEST(BodyForce, PressedDropTakesTheYoungLaplaceShapeOnAnyThreadCount) {
  const ValidationRun& run = test::FindRun("wetting_60_bond_0.5");
  RunSummary one, two;
  ASSERT_EQ(RunValidation(run, test::CasesDir(), test::TempOut(run.name + "_1"), 1, one), 0)
      << one.message;
  ASSERT_EQ(RunValidation(run, test::CasesDir(), test::TempOut(run.name + "_2"), 2, two), 0)
      << two.message;
  for (const char* q : {"contact_length", "height"})
    EXPECT_EQ(Measured(one, q), Measured(two, q)) << q;
  test::ExpectWithinPinned(two, run);
}

}  // namespace
}  // namespace droplab
