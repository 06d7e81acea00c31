// Contact lines moved by forces (surface.contact_model = "force", engine/contact_line_force.h)
// in the validation runs that set them up (app/case/validation_runs.cpp): the paper's drop settles
// at its static angle on 1 and 2 threads alike, on the incline the window holds the drop at
// 0.9 times the 2D Furmidge load and lets both of its lines slide at 1.1 times, and with line
// friction the drop spreads at Blake's law.
#include <gtest/gtest.h>

#include <cmath>

#include "support/pinned.h"

namespace droplab {
namespace {

constexpr double kDx = 5e-6;

// Measured 2026-12-21 (README, Contact lines): the 60 degree drop +0.11 % in contact length,
// -0.31 % in height, -0.41 degrees; the 120 degree one +0.51 %, -0.67 %, +0.10 and +0.08.
TEST(ContactLineForceRuns, DropsSettleAtTheirStaticAngleOnAnyThreadCount) {
  const ValidationRun& run = FindValidationRun("wetting_60_force");
  RunSummary one, two;
  ASSERT_EQ(RunValidation(run, test::CasesDir(), test::TempOut(run.name + "_1"), 1, one), 0)
      << one.message;
  ASSERT_EQ(RunValidation(run, test::CasesDir(), test::TempOut(run.name + "_2"), 2, two), 0)
      << two.message;
  for (const char* q : {"contact_length", "height", "angle_left", "angle_right"})
    EXPECT_EQ(Measured(one, q), Measured(two, q)) << q;
  test::ExpectWithinPinned(two, run.name,
                           {{"contact_length", +0.0011},
                            {"height", -0.0031},
                            {"angle_left", -0.41},
                            {"angle_right", -0.41}});
  test::ExpectValidationRunWithinPinned("wetting_120_force", {{"contact_length", +0.0051},
                                                              {"height", -0.0067},
                                                              {"angle_left", +0.10},
                                                              {"angle_right", +0.08}});
}

// How far each contact point moved over the last 0.5 ms (the run's last quarter).
std::vector<double> LateMoves(const std::string& name) {
  const ValidationRun& run = FindValidationRun(name);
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
// measured 2026-12-21, the largest deviation 3.21 % (README, Contact lines), pinned within the
// length budget of support/pinned.h.
TEST(ContactLineForceRuns, LineFrictionSpreadsTheDropAtBlakesLaw) {
  const ValidationRun& run = FindValidationRun("wetting_60_friction_force");
  RunSummary s;
  ASSERT_EQ(RunValidation(run, test::CasesDir(), test::TempOut(run.name), 0, s), 0) << s.message;
  const double deviation = Measured(s, "law_deviation");
  ::testing::Test::RecordProperty("law_deviation", std::to_string(deviation));
  EXPECT_NEAR(deviation, 0.0321, test::kLengthBudget);
}

}  // namespace
}  // namespace droplab
