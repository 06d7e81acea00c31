// The analytic answers (engine/reference.cpp) against the numbers printed in METHOD.md
// section 6, and against shapes computed here another way: the meniscus arc and the drop's cap
// built as circles and their areas integrated numerically, instead of the closed forms.
#include "engine/reference.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "support/test_cases.h"

namespace droplab {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kMm = 1e-3;

// Midpoint rule; 2e5 intervals put the integrals below within 1e-9 of their values.
template <class F>
double Integrate(F f, double a, double b, int n = 200000) {
  const double h = (b - a) / n;
  double sum = 0;
  for (int k = 0; k < n; ++k) sum += f(a + (k + 0.5) * h);
  return sum * h;
}

Params Tank(double theta_deg) {
  Params p;
  p.domain_min = Vec2(0, 0);
  p.domain_max = Vec2(5 * kMm, 2.5 * kMm);  // W = 5 mm (METHOD.md section 5)
  p.diagnostics = DiagnosticsKind::kMeniscus;
  for (WallSpec& w : p.walls) w.contact_angle_deg = theta_deg;
  return p;
}

// The level, relative to the flat start, where the arc meets the wall and at the middle: the
// arc is the circle through both walls at the contact angle, placed so that the liquid's area
// is the flat level's.
struct Meniscus {
  double rise, centre;
};
Meniscus ArcByIntegration(double theta_deg, double W) {
  const double th = theta_deg * kPi / 180, R = W / (2 * std::abs(std::cos(th)));
  const double s = std::cos(th) > 0 ? 1.0 : -1.0;  // wetting: the arc bends down, centre above
  const auto below_centre = [&](double x) { return std::sqrt(R * R - (x - W / 2) * (x - W / 2)); };
  // y(x) = yc - s * below_centre(x), and the mean of y over the width is the flat level, 0.
  const double yc = s * Integrate(below_centre, 0, W) / W;
  return {yc - s * below_centre(0), yc - s * below_centre(W / 2)};
}

TEST(Reference, TankMatchesMethodAndTheIntegratedArc) {
  struct Printed {
    double theta, rise_mm, centre_mm;
  };
  // METHOD.md section 6: wall rise 1.024 mm and centre drop 0.420 mm at 30 degrees, 0.453 and
  // 0.217 mm at 60, printed to the micrometre.
  for (const Printed m : {Printed{30, 1.024, -0.420}, Printed{60, 0.453, -0.217}}) {
    const Diagnostics d = ReferenceAnswers(Tank(m.theta), 0);
    EXPECT_NEAR(d.Get("rise_left") / kMm, m.rise_mm, 0.0005) << m.theta;
    EXPECT_NEAR(d.Get("rise_right") / kMm, m.rise_mm, 0.0005) << m.theta;
    EXPECT_NEAR(d.Get("level_centre") / kMm, m.centre_mm, 0.0005) << m.theta;
  }
  for (const double theta : {30.0, 60.0, 75.0, 105.0, 120.0, 150.0}) {
    const Meniscus arc = ArcByIntegration(theta, 5 * kMm);
    const Diagnostics d = ReferenceAnswers(Tank(theta), 0);
    EXPECT_NEAR(d.Get("rise_left"), arc.rise, 1e-9 * kMm) << theta;
    EXPECT_NEAR(d.Get("level_centre"), arc.centre, 1e-9 * kMm) << theta;
  }
  // 90 degrees: a flat level.
  EXPECT_EQ(ReferenceAnswers(Tank(90), 0).Get("rise_left"), 0.0);
}

// The part above the wall of a circle of radius R that meets the wall at angle theta (its
// centre at height -R cos theta), its area integrated column by column.
double CapArea(double R, double th) {
  const double c = -R * std::cos(th);
  return Integrate(
      [&](double x) {
        const double s = std::sqrt(std::max(0.0, R * R - x * x));
        return std::max(0.0, (c + s) - std::max(0.0, c - s));
      },
      -R, R);
}

TEST(Reference, DropMatchesMethodAndTheIntegratedCap) {
  const double area = kPi * 0.06 * kMm * 0.06 * kMm;  // METHOD.md: A = pi (0.06 mm)^2
  const int n_main = 1000;
  Params p;
  p.diagnostics = DiagnosticsKind::kDrop;
  p.dx = std::sqrt(area / n_main);
  struct Printed {
    double theta, length_mm;
  };
  // METHOD.md section 6: L = 0.235, 0.170 and 0.116 mm at 60, 90 and 120 degrees.
  for (const Printed m : {Printed{60, 0.235}, Printed{90, 0.170}, Printed{120, 0.116}}) {
    for (WallSpec& w : p.walls) w.contact_angle_deg = m.theta;
    const Diagnostics d = ReferenceAnswers(p, n_main);
    EXPECT_NEAR(d.Get("contact_length") / kMm, m.length_mm, 0.0005) << m.theta;
    EXPECT_EQ(d.Get("angle_left"), m.theta);
    EXPECT_EQ(d.Get("angle_right"), m.theta);
    // The cap's radius found by bisection on its integrated area.
    const double th = m.theta * kPi / 180;
    double lo = 0.01 * kMm, hi = 1 * kMm;
    for (int k = 0; k < 100; ++k) (CapArea(0.5 * (lo + hi), th) < area ? lo : hi) = 0.5 * (lo + hi);
    const double R = 0.5 * (lo + hi);
    EXPECT_NEAR(d.Get("contact_length"), 2 * R * std::sin(th), 1e-9 * kMm) << m.theta;
    EXPECT_NEAR(d.Get("height"), R * (1 - std::cos(th)), 1e-9 * kMm) << m.theta;
  }
}

TEST(Reference, LaplaceJumpOfThePaperDrop) {
  // METHOD.md section 6: sigma / R = 841 Pa for R = 0.06 mm (sigma of the paper's oil-water
  // pair). The free drop of 452 lattice cells of 5 um (the disc of 12 spacings, pi 12^2 = 452.4)
  // has R = 0.05998 mm.
  Params p;
  p.diagnostics = DiagnosticsKind::kFreeDrop;
  p.sigma = test::kSigma;
  p.dx = 5e-6;
  const Diagnostics d = ReferenceAnswers(p, 452);
  EXPECT_NEAR(AreaRadius(p, 452), 0.06 * kMm, 0.0005 * kMm);
  EXPECT_NEAR(d.Get("pressure_jump"), 841.0, 1.0);
  EXPECT_EQ(d.Get("deformation"), 0);
}

}  // namespace
}  // namespace droplab
