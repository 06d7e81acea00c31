// The interface measurements (METHOD.md section 7) read back an interface whose shape is known:
// the particles of a case get a smoothed colour made from the signed distance to an analytic arc
// or cap, and the diagnostics must return that shape's wall rise or contact length. This is the
// measurement alone, no physics: its error here is the error it adds to every validation run.
#include "engine/diagnostics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "app/case/case_file.h"
#include "engine/reference.h"
#include "engine/setup.h"
#include "support/test_paths.h"

namespace droplab {
namespace {

constexpr double kPi = std::numbers::pi;

// A colour profile across the interface with the width of a real one (about 2h either side);
// 1 on the main side (distance > 0), 0.5 exactly on the interface.
double ColourAcross(double distance, double h) { return 0.5 * (1.0 + std::tanh(distance / h)); }

Solver WithColour(const Params& p, const auto& signed_distance) {
  State s = BuildInitialState(p);
  for (int i = 0; i < s.n_fluid; ++i) s.cbar[i] = ColourAcross(signed_distance(s.pos[i]), p.h());
  return Solver(p, std::move(s), /*resume=*/true);
}

// The tank's meniscus at theta through the water: an arc of radius W / (2 |cos theta|) whose
// height at the walls is the reference rise.
void CheckMeniscus(double theta_deg) {
  const Params p =
      LoadCase(test::CasePath("tank"), {"surface.contact_angle=" + std::to_string(theta_deg)})
          .params;
  const Diagnostics ref = ReferenceAnswers(p, 0);
  const double theta = theta_deg * kPi / 180, W = p.domain_max.x() - p.domain_min.x();
  const double R = W / (2 * std::abs(std::cos(theta)));
  const double half_chord = std::sqrt(R * R - 0.25 * W * W);
  const double y_wall = p.meniscus_level + ref.Get("rise_left");
  const double sign = std::cos(theta) > 0 ? 1.0 : -1.0;  // centre above (rising) or below
  const Vec2 centre(0.5 * W, y_wall + sign * half_chord);
  const Solver solver = WithColour(p, [&](const Vec2& x) {
    return sign * ((x - centre).norm() - R);  // water below the arc
  });
  const Diagnostics d = Measure(solver);
  // 1 % of the rise: a few micrometres, a tenth of a spacing.
  for (const char* side : {"rise_left", "rise_right"})
    EXPECT_NEAR(d.Get(side), ref.Get(side), 0.01 * std::abs(ref.Get(side)))
        << side << " at " << theta_deg << " degrees";
  EXPECT_NEAR(d.Get("level_centre"), ref.Get("level_centre"),
              0.01 * std::abs(ref.Get("level_centre")));
}

TEST(Measure, ReadsTheWallRiseOfAnArcAt30Degrees) { CheckMeniscus(30); }
TEST(Measure, ReadsTheWallRiseOfAnArcAt60Degrees) { CheckMeniscus(60); }
TEST(Measure, ReadsTheWallDepressionOfAnArcAt120Degrees) { CheckMeniscus(120); }

// The wetting case's drop as the cap of its own area at theta, on the bottom wall.
void CheckCap(double theta_deg) {
  const Params p =
      LoadCase(test::CasePath("wetting"), {"surface.contact_angle=" + std::to_string(theta_deg)})
          .params;
  const State initial = BuildInitialState(p);
  int n_main = 0;
  for (int i = 0; i < initial.n_fluid; ++i) n_main += initial.phase[i] == p.main_phase;
  const Diagnostics ref = ReferenceAnswers(p, n_main);
  const double theta = theta_deg * kPi / 180;
  const double L = ref.Get("contact_length"), R = 0.5 * L / std::sin(theta);
  const Vec2 centre(0.5 * (p.domain_min.x() + p.domain_max.x()),
                    p.domain_min.y() - R * std::cos(theta));
  const Solver solver = WithColour(p, [&](const Vec2& x) { return R - (x - centre).norm(); });
  const Diagnostics d = Measure(solver);
  // 1 % of the contact length: a quarter of a spacing at 120 degrees.
  EXPECT_NEAR(d.Get("contact_length"), L, 0.01 * L) << theta_deg << " degrees";
  EXPECT_NEAR(d.Get("height"), ref.Get("height"), 0.02 * ref.Get("height")) << theta_deg;
  EXPECT_NEAR(d.Get("angle_left"), theta_deg, 2.0);
  EXPECT_NEAR(d.Get("angle_right"), theta_deg, 2.0);
}

TEST(Measure, ReadsTheContactLengthOfACapAt60Degrees) { CheckCap(60); }
TEST(Measure, ReadsTheContactLengthOfACapAt90Degrees) { CheckCap(90); }
TEST(Measure, ReadsTheContactLengthOfACapAt120Degrees) { CheckCap(120); }

// A free drop compressed by 0.1 % (its Tait pressure B (1.001^7 - 1)) in water at rest density,
// so the jump read between R / 2 and R + 2h is that pressure whatever the drop's size; the
// lattice disc has no deformation, and an ellipse of 14.4 by 10 spacings has
// (a^2 - b^2) / (a^2 + b^2) = 0.349 less its lattice's 0.016 (0.333, summed over its cells).
TEST(Measure, ReadsTheJumpAndTheDeformationOfAFreeDrop) {
  for (const char* shape : {"circle", "ellipse"}) {
    std::vector<std::string> set;
    if (std::string(shape) == "ellipse")
      set = {"fill.1.shape=ellipse", "fill.1.radius_x=0.072e-3", "fill.1.radius_y=0.05e-3"};
    const Params p = LoadCase(test::CasePath("free_drop"), set).params;
    State s = BuildInitialState(p);
    for (int i = 0; i < s.n_fluid; ++i)
      if (s.phase[i] == p.main_phase) s.rho[i] *= 1.001;
    const Solver solver(p, std::move(s), /*resume=*/true);
    const Diagnostics d = Measure(solver);
    const double jump = p.TaitB() * (std::pow(1.001, 7) - 1);
    EXPECT_NEAR(d.Get("pressure_jump"), jump, 1e-9 * jump) << shape;
    EXPECT_NEAR(d.Get("centroid_x"), 0.15e-3, 1e-12) << shape;
    EXPECT_NEAR(d.Get("centroid_y"), 0.15e-3, 1e-12) << shape;
    const double a = 0.072, b = 0.05;
    const double expected = std::string(shape) == "ellipse" ? (a * a - b * b) / (a * a + b * b) : 0;
    EXPECT_NEAR(d.Get("deformation"), expected, 0.02) << shape;
    EXPECT_EQ(d.Get("mean_speed"), 0) << shape;
  }
}

// The drop's area-equivalent radius sets the reference: sigma / R, R = sqrt(N_main dx^2 / pi).
TEST(Measure, FreeDropReferenceIsLaplaceOfItsArea) {
  const Params p = LoadCase(test::CasePath("free_drop"), {}).params;
  const Diagnostics ref = ReferenceAnswers(p, 448);
  EXPECT_DOUBLE_EQ(ref.Get("pressure_jump"), p.sigma / std::sqrt(448 * 25e-12 / kPi));
  EXPECT_EQ(ref.Get("deformation"), 0);
}

}  // namespace
}  // namespace droplab
