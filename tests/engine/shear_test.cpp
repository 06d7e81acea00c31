// The shear case runs to the paper's last frame, 0.34 ms, and the flow moves the drop downstream.
#include <gtest/gtest.h>

#include <algorithm>

#include "app/case/case_file.h"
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

// A run that starts at an event's time (time 0, or a restart at 0.265 ms) gets it at once: a
// step could not land on it (it stopped with "time step is not positive").
TEST(Shear, AnEventAtTheStartHappensAtOnce) {
  for (const char* kind : {"shear_flow", "shear_drive"}) {
    const Params p =
        LoadCase(test::CasePath("shear"), {"events.0.time=0", std::string("events.0.kind=") + kind})
            .params;
    Solver solver(p);
    const State& s = solver.state();
    double fastest = 0;
    for (int i = 0; i < s.n_fluid; ++i) fastest = std::max(fastest, s.vel[i].x());
    EXPECT_NEAR(fastest, 1.32, 0.01) << kind;
    EXPECT_EQ(solver.Step(1e-3), std::nullopt) << kind;
  }
}

}  // namespace
}  // namespace droplab
