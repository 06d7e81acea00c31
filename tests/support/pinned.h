#pragma once
// Physics tolerances pinned to what the validation runs measured: each quantity's tolerance
// is its measured error plus a stated margin, so a regression of a percent fails instead of
// hiding under a flat 5 %. Results are the same bytes on any thread count; the margins are for
// the last bits of libm, which may differ between CPUs of this kind and grow over a run.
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
inline constexpr double kLengthMargin = 0.005;  // 0.5 percentage points
inline constexpr double kAngleMargin = 0.5;     // degrees

struct Pinned {
  const char* quantity;
  double measured_error;  // as defined above, when the tolerance was set
};

inline void ExpectWithinPinned(const RunSummary& s, const std::string& run,
                               const std::vector<Pinned>& pins) {
  for (const Pinned& p : pins) {
    const double measured = Measured(s, p.quantity),
                 reference = s.reference.Get(p.quantity);
    const bool angle = std::string(p.quantity).rfind("angle", 0) == 0;
    const double error =
        angle ? measured - reference : (measured - reference) / std::abs(reference);
    const double tolerance = std::abs(p.measured_error) + (angle ? kAngleMargin : kLengthMargin);
    ::testing::Test::RecordProperty(p.quantity, std::to_string(measured));
    EXPECT_LE(std::abs(error), tolerance)
        << run << " " << p.quantity << ": " << measured << " against " << reference << ", error "
        << (angle ? error : 100 * error) << (angle ? " deg" : " %") << "; measured "
        << (angle ? p.measured_error : 100 * p.measured_error) << (angle ? " deg" : " %")
        << " when the tolerance was set";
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
