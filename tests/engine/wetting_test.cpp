// The oil drop wets the wall to the circular cap of its own area (METHOD.md section 6), at the
// paper's resolution, as set up in app/case/validation_runs.cpp (drag against the ringing, last
// quarter of 0.6 ms averaged): contact length, height and both fitted angles, as the validation
// table shows them.
#include <gtest/gtest.h>

#include <map>

#include "support/pinned.h"

namespace droplab {
namespace {

// Errors measured on 2026-12-17 (the README's accuracy table; artificial stress without a share in
// the pressure gradient): lengths relative to the reference, angles in degrees above the contact
// angle. The angles' bias of 0.8 to 1.8 degrees is most of the contact lengths' error (README,
// Accuracy).
const std::map<std::string, std::vector<test::Pinned>> kMeasured = {
    {"wetting_60",
     {{"contact_length", -0.0077},
      {"height", +0.0062},
      {"angle_left", 0.820},
      {"angle_right", 0.813}}},
    {"wetting_90",
     {{"contact_length", -0.0245},
      {"height", +0.0126},
      {"angle_left", 1.793},
      {"angle_right", 1.810}}},
    {"wetting_120",
     {{"contact_length", -0.0062},
      {"height", +0.0032},
      {"angle_left", 1.397},
      {"angle_right", 1.403}}},
};

class Wetting : public ::testing::TestWithParam<const char*> {};

TEST_P(Wetting, DropMatchesTheCap) {
  test::ExpectValidationRunWithinPinned(GetParam(), kMeasured.at(GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Angles, Wetting,
                         ::testing::Values("wetting_60", "wetting_90", "wetting_120"));

}  // namespace
}  // namespace droplab
