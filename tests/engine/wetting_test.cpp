// The oil drop wets the wall to the circular cap of its own area (METHOD.md section 6), at the
// paper's resolution. Damping (a drag of 1e4 / s) removes the drop's ringing, about a 0.23 ms
// period, so that 0.6 ms reach equilibrium; the last quarter of the run is averaged.
#include <gtest/gtest.h>

#include "case_runner.h"

namespace droplab {
namespace {

class Wetting : public ::testing::TestWithParam<int> {};

TEST_P(Wetting, ContactLengthMatchesTheCap) {
  const int angle = GetParam();
  const test::CaseRun run = test::RunCaseFile(
      "wetting", {"surface.contact_angle=" + std::to_string(angle), "damping.rate=1e4",
                  "time.end=0.6e-3", "diagnostics.equilibrium_fraction=0.25"});
  const double measured = run.equilibrium.Get("contact_length");
  const double expected = run.reference.Get("contact_length");
  RecordProperty("contact_length", std::to_string(measured));
  RecordProperty("reference", std::to_string(expected));
  // 5 %: the target, about one particle spacing on each end at 90 degrees.
  EXPECT_NEAR(measured, expected, 0.05 * expected) << angle << " degrees";
}

INSTANTIATE_TEST_SUITE_P(Angles, Wetting, ::testing::Values(60, 90, 120));

}  // namespace
}  // namespace droplab
