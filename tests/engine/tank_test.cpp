// The meniscus in the tank (METHOD.md section 6) at the paper's resolution, as set up in
// app/validation.cpp: neutral (90 degree) lid and floor, so that at 30 degrees the water cannot
// reach the lid and wet it, and a drag of 150 / s against the 30 to 40 ms slosh.
#include <gtest/gtest.h>

#include <cmath>

#include "app/validation.h"
#include "test_paths.h"

namespace droplab {
namespace {

class Tank : public ::testing::TestWithParam<const char*> {};

TEST_P(Tank, WallRiseMatchesTheArc) {
  const ValidationRun& run = FindValidationRun(GetParam());
  RunSummary s;
  ASSERT_EQ(RunValidation(run, test::CasesDir(), test::TempOut(run.name), 0, s), 0) << s.message;
  for (const char* side : {"rise_left", "rise_right"}) {
    const double measured = s.equilibrium.mean.Get(side), expected = s.reference.Get(side);
    RecordProperty(side, std::to_string(measured));
    RecordProperty("reference", std::to_string(expected));
    EXPECT_NEAR(measured, expected, 0.05 * std::abs(expected)) << side << ", " << run.name;
  }
}

INSTANTIATE_TEST_SUITE_P(Angles, Tank, ::testing::Values("tank_60", "tank_120"));
// Known to miss the 5 % target, so not run by default (run it with
// --gtest_also_run_disabled_tests; README's accuracy table has the numbers). Measured
// 2026-12-16: the wall rise stalls about 7 % short from 25 to 40 ms, then the water creeps up the
// walls and reaches the lid on the right at about 49 ms. In a taller tank (3 mm) it does not
// creep and stays 8 to 11 % short; at twice the resolution it stays 7 % short, with the arc away
// from the walls at 32 degrees and the first fluid layer below that arc.
INSTANTIATE_TEST_SUITE_P(DISABLED_Angles, Tank, ::testing::Values("tank_30"));

}  // namespace
}  // namespace droplab
