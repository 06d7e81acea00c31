// The oil drop wets the wall to the circular cap of its own area (METHOD.md section 6), at the
// paper's resolution, as set up in app/case/validation_runs.cpp (drag against the ringing, last
// quarter of 0.6 ms averaged): contact length, height and both fitted angles, as the validation
// table shows them.
#include <gtest/gtest.h>

#include <map>

#include "app/case/validation_runs.h"
#include "support/pinned.h"
#include "support/test_paths.h"

namespace droplab {
namespace {

// Errors measured on 2026-12-16 (the README's accuracy table): lengths relative to the
// reference, angles in degrees above the contact angle. The angles' bias of 0.6 to 1.8 degrees
// is most of the contact lengths' error (README, Accuracy).
const std::map<std::string, std::vector<test::Pinned>> kMeasured = {
    {"wetting_60",
     {{"contact_length", -0.0075},
      {"height", +0.0037},
      {"angle_left", 0.598},
      {"angle_right", 0.595}}},
    {"wetting_90",
     {{"contact_length", -0.0233},
      {"height", +0.0111},
      {"angle_left", 1.834},
      {"angle_right", 1.849}}},
    {"wetting_120",
     {{"contact_length", -0.0080},
      {"height", +0.0035},
      {"angle_left", 1.451},
      {"angle_right", 1.453}}},
};

class Wetting : public ::testing::TestWithParam<const char*> {};

TEST_P(Wetting, DropMatchesTheCap) {
  const ValidationRun& run = FindValidationRun(GetParam());
  RunSummary s;
  ASSERT_EQ(RunValidation(run, test::CasesDir(), test::TempOut(run.name), 0, s), 0) << s.message;
  test::ExpectWithinPinned(s, run.name, kMeasured.at(run.name));
}

INSTANTIATE_TEST_SUITE_P(Angles, Wetting,
                         ::testing::Values("wetting_60", "wetting_90", "wetting_120"));

}  // namespace
}  // namespace droplab
