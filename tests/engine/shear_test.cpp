// The shear case runs to the paper's last frame, 0.34 ms, and the flow moves the drop downstream.
#include <gtest/gtest.h>

#include "case_runner.h"

namespace droplab {
namespace {

TEST(Shear, DropMovesDownstreamWithoutBlowingUp) {
  const test::CaseRun run = test::RunCaseFile("shear", {});
  ASSERT_FALSE(run.series.empty());
  ASSERT_NEAR(run.t.back(), 0.34e-3, 1e-12);
  // Centroid just before the flow starts (0.265 ms) against the end.
  double x_before = 0;
  for (size_t k = 0; k < run.t.size(); ++k)
    if (run.t[k] <= 0.265e-3) x_before = run.series[k].Get("centroid_x");
  const double x_after = run.series.back().Get("centroid_x");
  RecordProperty("centroid_shift_m", std::to_string(x_after - x_before));
  // In 75 us at a mean water speed near the drop of about 0.3 m/s the drop moves some
  // micrometres; demand at least one particle spacing.
  EXPECT_GT(x_after - x_before, run.params.dx);
}

}  // namespace
}  // namespace droplab
