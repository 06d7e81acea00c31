// Free oil drops in water (cases/free_drop.toml), as set up in app/case/validation_runs.cpp.
// Laplace: drops 8 and 12 spacings in radius in a periodic box five radii wide, held by a drag of
// 1e5 / s that has the acoustic ringing of the start gone by 0.05 ms, the jump averaged over the
// last quarter of 0.1 ms, against sigma / R (R the radius of the drop's area).
// Oscillation: the paper's drop started as an ellipse (e = 0.1), undamped, its n = 2 period from
// the deformation's extrema over 0.6 ms, against the viscous linear mode (README, Convergence).
#include <gtest/gtest.h>

#include <map>

#include "support/pinned.h"

namespace droplab {
namespace {

// Measured (the README's accuracy table): the jumps within 2 % at 8 spacings and 1 % at 12; the
// period 2.4 % short of the viscous mode's at 12 spacings (README, Convergence), pinned to
// today's method.
const std::map<std::string, std::vector<test::Pinned>> kMeasured = {
    {"laplace_8", {{"pressure_jump", +0.0153}}},
    {"laplace_12", {{"pressure_jump", +0.0001}}},
    {"oscillation_12", {{"period", -0.0244}}},
};

class FreeDrop : public ::testing::TestWithParam<const char*> {};

TEST_P(FreeDrop, MatchesTheAnalyticDrop) {
  test::ExpectValidationRunWithinPinned(GetParam(), kMeasured.at(GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Runs, FreeDrop,
                         ::testing::Values("laplace_8", "laplace_12", "oscillation_12"));

}  // namespace
}  // namespace droplab
