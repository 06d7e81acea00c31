// The meniscus in the tank (METHOD.md section 6) at the paper's resolution, as set up in
// cases/validation/tank.toml (and held to the errors pinned there): neutral (90 degree) lid and
// floor, so that at 30 degrees the water cannot reach the lid and wet it, and a drag of 250 / s
// against the 30 to 40 ms slosh. The case file's background pressure keeps the water from creeping
// up the walls through the oil. Wall rise on both sides and the level at the centre, as the
// validation table shows them.
#include <gtest/gtest.h>

#include "support/pinned.h"

namespace droplab {
namespace {

class Tank : public ::testing::TestWithParam<const char*> {};

TEST_P(Tank, MeniscusMatchesTheArc) { test::ExpectValidationRunWithinPinned(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Angles, Tank, ::testing::Values("tank_30", "tank_60", "tank_120"));

}  // namespace
}  // namespace droplab
