// The shear case runs to the paper's last frame, 0.34 ms, and the flow moves the drop downstream.
#include <gtest/gtest.h>

#include "app/case/run_case.h"
#include "support/test_paths.h"

namespace droplab {
namespace {

TEST(Shear, DropMovesDownstreamWithoutBlowingUp) {
  RunOptions opt;
  opt.case_path = test::CasePath("shear");
  opt.out_dir = test::TempOut("shear");
  opt.progress = false;
  RunSummary s;
  Series series;
  ASSERT_EQ(RunCase(opt, &s, &series), 0) << s.message;
  ASSERT_NEAR(series.t.back(), 0.34e-3, 1e-12);
  // Centroid when the flow starts (0.265 ms) against the end.
  double x_before = 0;
  for (size_t k = 0; k < series.t.size(); ++k)
    if (series.t[k] <= 0.265e-3) x_before = series.rows[k].Get("centroid_x");
  const double x_after = series.rows.back().Get("centroid_x");
  RecordProperty("centroid_shift_m", std::to_string(x_after - x_before));
  // Demand at least one particle spacing (5 um) of travel in the 75 us of shear.
  EXPECT_GT(x_after - x_before, s.dx);
}

}  // namespace
}  // namespace droplab
