// The meniscus in the tank (METHOD.md section 6) at the paper's resolution. The side walls have
// the angle under test; the lid and floor are neutral (90 degrees), so that at 30 degrees the
// water cannot reach the lid and wet it, and a drag of 150 / s removes the 30 to 40 ms slosh so
// that 60 ms reach equilibrium. The last fifth of the run is averaged.
#include <gtest/gtest.h>

#include "case_runner.h"

namespace droplab {
namespace {

class Tank : public ::testing::TestWithParam<int> {};

TEST_P(Tank, WallRiseMatchesTheArc) {
  const int angle = GetParam();
  const std::string a = std::to_string(angle);
  const test::CaseRun run = test::RunCaseFile(
      "tank", {"walls.left.contact_angle=" + a, "walls.right.contact_angle=" + a,
               "walls.top.contact_angle=90", "walls.bottom.contact_angle=90",
               "damping.rate=150", "time.end=60e-3", "time.output_interval=1e-3"});
  for (const char* side : {"rise_left", "rise_right"}) {
    const double measured = run.equilibrium.Get(side), expected = run.reference.Get(side);
    RecordProperty(side, std::to_string(measured));
    RecordProperty("reference", std::to_string(expected));
    EXPECT_NEAR(measured, expected, 0.05 * std::abs(expected)) << side << " at " << angle << " degrees";
  }
}

INSTANTIATE_TEST_SUITE_P(Angles, Tank, ::testing::Values(30, 60, 120));

}  // namespace
}  // namespace droplab
