// Free oil drops in water settle to the Laplace pressure jump sigma / R (2D), as set up in
// app/case/validation_runs.cpp: a periodic box five radii wide, a drag of 1e5 / s that has the
// acoustic ringing of the start gone by 0.05 ms, the jump averaged over the last quarter of
// 0.1 ms. (With 2e4 / s the ringing was still +-100 Pa at 0.1 ms, and one snapshot read the
// 12-spacing drop anywhere from -8 % to +4 %.)
#include <gtest/gtest.h>

#include <map>

#include "support/pinned.h"

namespace droplab {
namespace {

// Measured on 2026-12-17 (`droplab validate laplace_8 laplace_12`), relative to sigma / R with
// R the radius of the drop's area. The deficit grows towards 5 % with the resolution (the
// README's accuracy table; issue 15), so these pin today's method, not the answer.
const std::map<std::string, std::vector<test::Pinned>> kMeasured = {
    {"laplace_8", {{"pressure_jump", -0.0226}}},
    {"laplace_12", {{"pressure_jump", -0.0374}}},
};

class Laplace : public ::testing::TestWithParam<const char*> {};

TEST_P(Laplace, FreeDropPressureJump) {
  test::ExpectValidationRunWithinPinned(GetParam(), kMeasured.at(GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Radii, Laplace, ::testing::Values("laplace_8", "laplace_12"));

}  // namespace
}  // namespace droplab
