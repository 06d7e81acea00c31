// The 2D Young-Laplace drop of engine/sessile_drop.h against what is known in closed form: the
// circular cap without a body force, the puddle's height when the drop is much wider than the
// capillary length, and the horizontal force balance on half the drop at any Bond number.
#include "engine/sessile_drop.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace droplab {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kArea = kPi * 0.06e-3 * 0.06e-3;  // the paper's drop

TEST(SessileDrop, IsTheCircularCapWithoutABodyForce) {
  for (double deg : {30.0, 60.0, 90.0, 120.0, 150.0}) {
    const double th = deg * kPi / 180;
    const double R = std::sqrt(kArea / (th - std::sin(th) * std::cos(th)));
    const SessileDrop d = SessileDropShape(kArea, th, 0.0);
    EXPECT_NEAR(d.contact_length / (2 * R * std::sin(th)), 1.0, 1e-9) << deg;
    EXPECT_NEAR(d.height / (R * (1 - std::cos(th))), 1.0, 1e-9) << deg;
    EXPECT_NEAR(d.apex_curvature * R, 1.0, 1e-9) << deg;
  }
}

// Half the drop, cut at the apex: the wall pushes across only, so along it the interface's pull
// sigma (1 - cos theta) balances the pressure jump on the cut, sigma (kappa_0 H + b H^2 / 2).
TEST(SessileDrop, HalfTheDropIsInBalanceAlongTheWall) {
  for (double bond : {-0.1, 0.5, 2.0, 10.0}) {
    for (double deg : {30.0, 60.0, 120.0, 150.0}) {
      const double th = deg * kPi / 180;
      const double b = bond / (0.06e-3 * 0.06e-3);
      const SessileDrop d = SessileDropShape(kArea, th, b);
      ASSERT_TRUE(std::isfinite(d.height)) << bond << " " << deg;
      const double H = d.height;
      // The quadrature's error, measured: at most 1.3e-9 (the Bond-10 puddle at 30 degrees).
      EXPECT_NEAR(d.apex_curvature * H + b * H * H / 2, 1 - std::cos(th), 1e-8)
          << bond << " " << deg;
    }
  }
}

TEST(SessileDrop, PressedOnItFlattensIntoAPuddle) {
  const double th = 60 * kPi / 180, b = 1.0 / (0.01e-3 * 0.01e-3);  // capillary length 10 um
  const SessileDrop d = SessileDropShape(kArea, th, b);
  EXPECT_NEAR(d.height * std::sqrt(b), 2 * std::sin(th / 2), 1e-6);
  // The puddle's flat top: its area is its height times its length, less the two rounded ends.
  EXPECT_NEAR(d.contact_length * d.height / kArea, 1.0, 0.2);
  // And a pressed drop is lower and wider than the cap of its area, a hanging one higher.
  const SessileDrop cap = SessileDropShape(kArea, th, 0.0);
  const SessileDrop pressed = SessileDropShape(kArea, th, 0.5 / (0.06e-3 * 0.06e-3));
  const SessileDrop hanging = SessileDropShape(kArea, th, -0.5 / (0.06e-3 * 0.06e-3));
  EXPECT_LT(pressed.height, cap.height);
  EXPECT_GT(pressed.contact_length, cap.contact_length);
  EXPECT_GT(hanging.height, cap.height);
  EXPECT_LT(hanging.contact_length, cap.contact_length);
}

TEST(SessileDrop, AHangingDropTooHeavyToHangHasNoShape) {
  // Hanging at 150 degrees with a Bond number of 20, the curvature would have to vanish.
  const double b = -20.0 / (0.06e-3 * 0.06e-3);
  EXPECT_TRUE(std::isnan(SessileDropShape(kArea, 150 * kPi / 180, b).height));
  EXPECT_TRUE(std::isnan(SessileDropShape(-1.0, 1.0, 0.0).height));
}

}  // namespace
}  // namespace droplab
