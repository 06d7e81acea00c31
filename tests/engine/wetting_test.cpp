// The oil drop wets the wall to the circular cap of its own area (METHOD.md section 6), at the
// paper's resolution, as set up in cases/validation/wetting.toml, held to the errors pinned there
// (drag against the ringing, last quarter of 0.6 ms averaged): contact length, height and both
// fitted angles, as the validation table shows them.
#include <gtest/gtest.h>

#include "support/pinned.h"

namespace droplab {
namespace {

class Wetting : public ::testing::TestWithParam<const char*> {};

TEST_P(Wetting, DropMatchesTheCap) { test::ExpectValidationRunWithinPinned(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Angles, Wetting,
                         ::testing::Values("wetting_60", "wetting_90", "wetting_120"));

}  // namespace
}  // namespace droplab
