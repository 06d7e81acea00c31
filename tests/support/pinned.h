#pragma once
// Physics results pinned to what the validation runs measured: each quantity's error against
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

struct Pinned {
  const char* quantity;
  double measured_error;  // as defined above, when the tolerance was set
};

inline void ExpectWithinPinned(const RunSummary& s, const std::string& run,
                               const std::vector<Pinned>& pins) {
  for (const Pinned& p : pins) {
    const double measured = Measured(s, p.quantity), reference = s.reference.Get(p.quantity);
    const bool angle = std::string(p.quantity).rfind("angle", 0) == 0;
    const double error =
        angle ? measured - reference : (measured - reference) / std::abs(reference);
    const double budget = angle ? kAngleBudget : kLengthBudget;
    ::testing::Test::RecordProperty(p.quantity, std::to_string(measured));
    EXPECT_LE(std::abs(error - p.measured_error), budget)
        << run << " " << p.quantity << ": " << measured << " against " << reference << ", error "
        << (angle ? error : 100 * error) << (angle ? " deg" : " %") << "; measured "
        << (angle ? p.measured_error : 100 * p.measured_error) << (angle ? " deg" : " %")
        << " when it was pinned";
  }
}

// Runs the validation run `name` on all threads and checks it against its pins.
inline void ExpectValidationRunWithinPinned(const std::string& name,
                                            const std::vector<Pinned>& pins) {
  const ValidationRun& run = FindValidationRun(name);
  RunSummary s;
  ASSERT_EQ(RunValidation(run, CasesDir(), TempOut(run.name), 0, s), 0) << s.message;
  ExpectWithinPinned(s, run.name, pins);
}

}  // namespace droplab::test
