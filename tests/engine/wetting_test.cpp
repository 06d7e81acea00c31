// The oil drop wets the wall to the circular cap of its own area (METHOD.md section 6), at the
// paper's resolution, as set up in app/validation.cpp (drag against the ringing, last quarter
// of 0.6 ms averaged).
#include <gtest/gtest.h>

#include "app/validation.h"
#include "test_paths.h"

namespace droplab {
namespace {

class Wetting : public ::testing::TestWithParam<const char*> {};

TEST_P(Wetting, ContactLengthMatchesTheCap) {
  const ValidationRun& run = FindValidationRun(GetParam());
  RunSummary s;
  ASSERT_EQ(RunValidation(run, test::CasesDir(), test::TempOut(run.name), 0, s), 0) << s.message;
  const double measured = s.equilibrium.mean.Get("contact_length");
  const double expected = s.reference.Get("contact_length");
  RecordProperty("contact_length", std::to_string(measured));
  RecordProperty("reference", std::to_string(expected));
  // 5 %: the target; about one particle spacing at each end of the 90 degree drop.
  EXPECT_NEAR(measured, expected, 0.05 * expected) << run.name;
}

INSTANTIATE_TEST_SUITE_P(Angles, Wetting,
                         ::testing::Values("wetting_60", "wetting_90", "wetting_120"));

}  // namespace
}  // namespace droplab
