// Contact-angle hysteresis (README, "Contact-angle hysteresis"), as the validation runs set it up
// (cases/validation/hysteresis.toml, incline.toml and any_wall.toml): the paper's wetting drop
// stops at the cap of the advancing angle, recedes to the cap of the receding angle, stays pinned
// inside a window that holds its angle and moves under a single static angle; and a drop measures
// the same on any wall.
#include <gtest/gtest.h>

#include <cmath>

#include "app/case/case_file.h"
#include "app/case/run_case.h"
#include "support/pinned.h"
#include "support/test_cases.h"

namespace droplab {
namespace {

constexpr double kDx = 5e-6;

RunSummary Validate(const std::string& name) {
  const ValidationRun& run = test::FindRun(name);
  RunSummary s;
  EXPECT_EQ(RunValidation(run, test::CasesDir(), test::TempOut(run.name), 0, s), 0) << s.message;
  return s;
}

// Contact length and height against the caps of 70 and 100 degrees.
TEST(Hysteresis, AdvancingDropStopsAtTheCapOfTheAdvancingAngle) {
  test::ExpectValidationRunWithinPinned("hysteresis_advancing");
}

TEST(Hysteresis, RecedingDropStopsAtTheCapOfTheRecedingAngle) {
  test::ExpectValidationRunWithinPinned("hysteresis_receding");
}

// The bounds, not pins: pinned, neither contact point moves a spacing in 0.5 ms; under a
// single angle of 50 degrees (its cap is 53 um longer than the 70 degree one's) each moves more
// than four.
TEST(Hysteresis, AWindowAroundTheDropsAnglePinsBothContactPoints) {
  const RunSummary s = Validate("hysteresis_pinned");
  const double drift = Measured(s, "contact_drift");
  RecordProperty("contact_drift", std::to_string(drift));
  EXPECT_LT(drift, 1.0 * kDx);
}

TEST(Hysteresis, ASingleStaticAngleMovesThem) {
  const RunSummary s = Validate("hysteresis_static_50");
  RecordProperty("contact_drift", std::to_string(Measured(s, "contact_drift")));
  EXPECT_GT(Measured(s, "contact_drift"), 4.0 * kDx);
}

// 2D Furmidge: at 0.8 times |drho| g A = sigma (cos theta_R - cos theta_A) the drop on the
// incline deforms and stops: over the last 40 % of its millisecond neither contact point moves
// half a spacing. (At 1.25 times it should keep moving and does not: README, Contact-angle
// hysteresis, says by how much the threshold is missed.)
TEST(Hysteresis, BelowTheFurmidgeThresholdTheDropStops) {
  const ValidationRun& run = test::FindRun("incline_0.8");
  RunSummary s;
  Series series;
  ASSERT_EQ(RunValidation(run, test::CasesDir(), test::TempOut(run.name), 0, s, &series), 0);
  const double t0 = series.t.front(), t1 = series.t.back();
  size_t from = 0;
  while (series.t[from] < t0 + 0.6 * (t1 - t0)) ++from;
  for (const char* end : {"contact_left", "contact_right"}) {
    const double moved = std::abs(series.rows.back().Get(end) - series.rows[from].Get(end));
    RecordProperty(end, std::to_string(moved));
    EXPECT_LT(moved, 0.5 * kDx) << end;
  }
}

// The floor's 60 degree drop (its contact length's error pinned in cases/validation/wetting.toml):
// on the ceiling and on the left wall within 1 % of that.
TEST(Hysteresis, ADropOnTheCeilingOrALeftWallMeasuresAsOnTheFloor) {
  const double kFloorError = test::PinOf(test::FindRun("wetting_60"), "contact_length");
  for (const char* name : {"wetting_60_ceiling", "wetting_60_left_wall"}) {
    const RunSummary s = Validate(name);
    const double error = Measured(s, "contact_length") / s.reference.Get("contact_length") - 1;
    RecordProperty(name, std::to_string(error));
    EXPECT_NEAR(error, kFloorError, 0.01) << name;
  }
}

// A window whose ends equal the static angle is no window: the same bytes as none.
TEST(Hysteresis, AClosedWindowChangesNothing) {
  const auto run = [](std::vector<std::string> set) {
    set.push_back("time.end=0.02e-3");
    Solver solver(LoadCase(test::CasePath("wetting"), set).params);
    test::RunTo(solver, 0.02e-3);
    return solver.state();
  };
  const State plain = run({});
  const State closed = run({"surface.advancing_angle=60", "surface.receding_angle=60"});
  ASSERT_EQ(plain.n_fluid, closed.n_fluid);
  for (int i = 0; i < plain.n_fluid; ++i) {
    ASSERT_EQ(plain.pos[i], closed.pos[i]) << i;
    ASSERT_EQ(plain.vel[i], closed.vel[i]) << i;
  }
}

}  // namespace
}  // namespace droplab
