// Blake's law for a drop spread by line friction (engine/spreading_law.h): the cap's angle for
// its base and area, and the law's relaxation to the static angle against its linearisation.
// Near L_eq, with A = (L / 2)^2 g(theta), g = (theta - sin cos) / sin^2, the cap's angle moves
// as dtheta / dL = -2 g / (L g'), g' = 2 - 2 cos theta (theta - sin cos) / sin^3, so
// L - L_eq decays as exp(-k t) with k = 4 sigma sin(theta_s) g / (zeta L_eq g').
#include "engine/spreading_law.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace droplab {
namespace {

constexpr double kArea = 1.12e-8;  // the paper's oil drop, m^2
constexpr double kSigma = 0.050475;

double CapArea(double length, double theta) {
  const double s = std::sin(theta);
  return 0.25 * length * length * (theta - s * std::cos(theta)) / (s * s);
}

TEST(SpreadingLaw, CapAngleIsTheAngleOfTheCapOfThatAreaAndBase) {
  for (const double deg : {20.0, 60.0, 90.0, 120.0, 170.0}) {
    const double theta = deg * std::numbers::pi / 180;
    const double length = 2e-4;
    EXPECT_NEAR(CapAngle(CapArea(length, theta), length), theta, 1e-12) << deg;
  }
}

TEST(SpreadingLaw, RelaxesToTheStaticAngleAtItsLinearRate) {
  const double zeta = 0.3;
  for (const double deg : {30.0, 60.0, 120.0}) {
    const double theta = deg * std::numbers::pi / 180, s = std::sin(theta), c = std::cos(theta);
    const double g = (theta - s * c) / (s * s), dg = 2 - 2 * c * (theta - s * c) / (s * s * s);
    const double l_eq = 2 * std::sqrt(kArea / g);
    const double k = 4 * kSigma * s * g / (zeta * l_eq * dg);
    const double l0 = l_eq * (1 + 1e-4);
    const std::vector<double> times = {1 / k, 3 / k};
    const std::vector<double> l = SpreadingByLineFriction(kArea, kSigma, theta, zeta, 0, l0, times);
    for (size_t j = 0; j < times.size(); ++j) {
      const double expected = (l0 - l_eq) * std::exp(-k * times[j]);
      // The linearisation's own error is of the order of the deviation, 1e-4, relative.
      EXPECT_NEAR((l[j] - l_eq) / expected, 1.0, 2e-3) << deg << " at " << times[j];
    }
  }
}

TEST(SpreadingLaw, ASpreadingDropApproachesItsCapFromBelowAndStops) {
  const double theta_s = 60 * std::numbers::pi / 180;
  const double l_eq = 2 * std::sqrt(kArea * std::pow(std::sin(theta_s), 2) /
                                    (theta_s - std::sin(theta_s) * std::cos(theta_s)));
  const std::vector<double> l =
      SpreadingByLineFriction(kArea, kSigma, theta_s, 0.3, 1e-4, 0.3 * l_eq, {2e-4, 1e-3, 1e-1});
  EXPECT_LT(l[0], l[1]);
  EXPECT_LT(l[1], l_eq);
  EXPECT_NEAR(l[2] / l_eq, 1.0, 1e-9);
}

}  // namespace
}  // namespace droplab
