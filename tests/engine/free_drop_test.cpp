// Free oil drops in water (cases/free_drop.toml), as set up in cases/validation/free_drop.toml
// and held to the errors pinned there.
// Laplace: drops 8 and 12 spacings in radius in a periodic box five radii wide, held by a drag of
// 1e5 / s that has the acoustic ringing of the start gone by 0.05 ms, the jump averaged over the
// last quarter of 0.1 ms, against sigma / R (R the radius of the drop's area).
// Oscillation: the paper's drop started as an ellipse (e = 0.1), undamped, its n = 2 period from
// the deformation's extrema over 0.6 ms, against the viscous linear mode (README, Convergence).
#include <gtest/gtest.h>

#include "support/pinned.h"

namespace droplab {
namespace {

class FreeDrop : public ::testing::TestWithParam<const char*> {};

TEST_P(FreeDrop, MatchesTheAnalyticDrop) { test::ExpectValidationRunWithinPinned(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Runs, FreeDrop,
                         ::testing::Values("laplace_8", "laplace_12", "oscillation_12"));

}  // namespace
}  // namespace droplab
