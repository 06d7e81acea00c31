// The meniscus in the tank (METHOD.md section 6) at the paper's resolution, as set up in
// app/case/validation_runs.cpp: neutral (90 degree) lid and floor, so that at 30 degrees the water
// cannot reach the lid and wet it, and a drag of 250 / s against the 30 to 40 ms slosh. The case
// file's background pressure keeps the water from creeping up the walls through the oil. Wall rise
// on both sides and the level at the centre, as the validation table shows them.
#include <gtest/gtest.h>

#include <map>

#include "support/pinned.h"

namespace droplab {
namespace {

// Errors measured on 2026-12-17 (the README's accuracy table; artificial stress without the
// background pressure and without a share in the pressure gradient), relative to the reference.
const std::map<std::string, std::vector<test::Pinned>> kMeasured = {
    {"tank_30", {{"rise_left", +0.0122}, {"rise_right", +0.0118}, {"level_centre", +0.0017}}},
    {"tank_60", {{"rise_left", +0.0067}, {"rise_right", +0.0067}, {"level_centre", +0.0051}}},
    {"tank_120", {{"rise_left", +0.0184}, {"rise_right", +0.0184}, {"level_centre", -0.0111}}},
};

class Tank : public ::testing::TestWithParam<const char*> {};

TEST_P(Tank, MeniscusMatchesTheArc) {
  test::ExpectValidationRunWithinPinned(GetParam(), kMeasured.at(GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Angles, Tank, ::testing::Values("tank_30", "tank_60", "tank_120"));

}  // namespace
}  // namespace droplab
