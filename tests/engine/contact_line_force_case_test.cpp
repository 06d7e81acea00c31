// Contact lines moved by forces (surface.contact_model = "force", engine/contact_line_force.h)
// in the validation runs that set them up (cases/validation/force.toml): the paper's drop settles
// at its static angle on 1 and 2 threads alike, on the incline the window holds the drop at
// 0.9 times the 2D Furmidge load and lets both of its lines slide at 1.1 times, and with line
// friction the drop spreads at Blake's law.
#include <gtest/gtest.h>

#include <cmath>

#include "support/pinned.h"

namespace droplab {
namespace {

constexpr double kDx = 5e-6;

TEST(ContactLineForceRuns, DropsSettleAtTheirStaticAngleOnAnyThreadCount) {
  const ValidationRun& run = test::FindRun("wetting_60_force");
  RunSummary one, two;
  ASSERT_EQ(RunValidation(run, test::CasesDir(), test::TempOut(run.name + "_1"), 1, one), 0)
      << one.message;
  ASSERT_EQ(RunValidation(run, test::CasesDir(), test::TempOut(run.name + "_2"), 2, two), 0)
      << two.message;
  for (const char* q : {"contact_length", "height", "angle_left", "angle_right"})
    EXPECT_EQ(Measured(one, q), Measured(two, q)) << q;
  test::ExpectWithinPinned(two, run);
  test::ExpectValidationRunWithinPinned("wetting_120_force");
}

// How far each contact point moved over the last 0.5 ms (the run's last quarter).
std::vector<double> LateMoves(const std::string& name) {
  const ValidationRun& run = test::FindRun(name);
  RunSummary s;
  Series series;
  EXPECT_EQ(RunValidation(run, test::CasesDir(), test::TempOut(run.name), 0, s, &series), 0)
      << s.message;
  if (series.t.empty()) return {};
  const double t0 = series.t.front(), t1 = series.t.back();
  size_t from = 0;
  while (series.t[from] < t0 + 0.75 * (t1 - t0)) ++from;
  std::vector<double> moved;
  for (const char* end : {"contact_left", "contact_right"}) {
    moved.push_back(std::abs(series.rows.back().Get(end) - series.rows[from].Get(end)));
    ::testing::Test::RecordProperty(name + "_" + end, std::to_string(moved.back()));
  }
  return moved;
}

// The bounds: at 0.9 g* neither contact point moves half a spacing over the last 0.5 ms;
// at 1.1 g* both move more than half a spacing (measured 2026-12-21: 0.17 and 0.13 um at 0.9 g*,
// 6.2 and 7.9 um at 1.1 g*).
TEST(ContactLineForceRuns, TheWindowHoldsBelowTheFurmidgeLoadAndNotAbove) {
  for (const double moved : LateMoves("incline_40_70_0.9_force")) EXPECT_LT(moved, 0.5 * kDx);
  const std::vector<double> above = LateMoves("incline_40_70_1.1_force");
  ASSERT_EQ(above.size(), 2u);
  for (const double moved : above) EXPECT_GT(moved, 0.5 * kDx);
}

// The undamped drop with zeta = 0.3 Pa s against Blake's law for its cap (engine/spreading_law.h):
// the largest deviation (README, Contact lines) within the length budget of support/pinned.h of
// the one pinned in cases/validation/force.toml.
TEST(ContactLineForceRuns, LineFrictionSpreadsTheDropAtBlakesLaw) {
  const ValidationRun& run = test::FindRun("wetting_60_friction_force");
  RunSummary s;
  ASSERT_EQ(RunValidation(run, test::CasesDir(), test::TempOut(run.name), 0, s), 0) << s.message;
  const double deviation = Measured(s, "law_deviation");
  ::testing::Test::RecordProperty("law_deviation", std::to_string(deviation));
  EXPECT_NEAR(deviation, test::PinOf(run, "law_deviation"), test::kLengthBudget);
}

}  // namespace
}  // namespace droplab
