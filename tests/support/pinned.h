#pragma once
// Physics results pinned to what the validation runs measured (the `pins` of their declarations
// in cases/validation/): each quantity's error against
// its analytic answer must stay within a regression budget of the error pinned when the test
// was written, in either direction, so a regression of a percent fails instead of hiding under
// a flat 5 %, and so does a sign flip. Results are the same bytes on any thread count and
// instruction path, so any move is a change of the method: the budget lets one that moves a
// result by less than half a point pass without new pins; a larger one remakes them.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "app/case/outputs.h"
#include "app/case/validation_runs.h"
#include "support/test_paths.h"

namespace droplab::test {

// Lengths: relative error (measured - reference) / |reference|, margin in percentage points.
// Angles (names starting "angle"): the difference in degrees, margin in degrees.
inline constexpr double kLengthBudget = 0.005;  // 0.5 percentage points
inline constexpr double kAngleBudget = 0.5;     // degrees

// The validation run of that name in the source tree's cases/validation/.
inline const ValidationRun& FindRun(const std::string& name) {
  return FindValidationRun(CasesDir(), name);
}

// The error pinned for `quantity` in the run's declaration (the test fails without one).
inline double PinOf(const ValidationRun& run, const std::string& quantity) {
  for (const Pin& p : run.pins)
    if (p.quantity == quantity) return p.error;
  ADD_FAILURE() << run.name << " has no pin for " << quantity << " in cases/validation/";
  return std::nan("");
}

// `run` is the declaration whose pins (Pin::error as defined above) `s` is held to.
inline void ExpectWithinPinned(const RunSummary& s, const ValidationRun& run) {
  EXPECT_FALSE(run.pins.empty()) << run.name << " has no pins in cases/validation/";
  for (const Pin& p : run.pins) {
    const double measured = Measured(s, p.quantity), reference = s.reference.Get(p.quantity);
    const bool angle = p.quantity.rfind("angle", 0) == 0;
    const double error =
        angle ? measured - reference : (measured - reference) / std::abs(reference);
    const double budget = angle ? kAngleBudget : kLengthBudget;
    ::testing::Test::RecordProperty(p.quantity.c_str(), std::to_string(measured));
    EXPECT_LE(std::abs(error - p.error), budget)
        << run.name << " " << p.quantity << ": " << measured << " against " << reference
        << ", error " << (angle ? error : 100 * error) << (angle ? " deg" : " %") << "; measured "
        << (angle ? p.error : 100 * p.error) << (angle ? " deg" : " %") << " when it was pinned";
  }
}

// Runs the validation run `name` on all threads and checks it against its pins.
inline void ExpectValidationRunWithinPinned(const std::string& name) {
  const ValidationRun& run = FindRun(name);
  RunSummary s;
  ASSERT_EQ(RunValidation(run, CasesDir(), TempOut(run.name), 0, s), 0) << s.message;
  ExpectWithinPinned(s, run);
}

}  // namespace droplab::test
