// The meniscus in the tank (METHOD.md section 6) at the paper's resolution, as set up in
// app/validation.cpp: neutral (90 degree) lid and floor, so that at 30 degrees the water cannot
// reach the lid and wet it, and a drag of 250 / s against the 30 to 40 ms slosh. The case file's
// background pressure keeps the water from creeping up the walls through the oil.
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

INSTANTIATE_TEST_SUITE_P(Angles, Tank, ::testing::Values("tank_30", "tank_60", "tank_120"));

}  // namespace
}  // namespace droplab
