// The contact-line force's law (engine/contact_line_force.h) on a line laid out by hand: the
// unbalanced Young force sigma (cos theta_s - cos theta_d) with a closed window, the line
// friction taken at the step's end speed of the contact point, and the window as a static
// friction that holds a line up to its cap and gives exactly the cap beyond it; the wall's
// support of the line's sunk particles.
#include "engine/contact_line_force.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/test_cases.h"

namespace droplab {
namespace {

constexpr double kDx = 5e-6;
constexpr double kDeg = std::numbers::pi / 180;

struct Line {
  Params p;
  State s;
  ContactLine line;
};

// Six fluid particles in the first two layers above the floor, normals along +x (the main phase
// to the right: the line advances along -x), at rest; no particle at the cut, so the
// interface's pull is sigma cos(theta_d).
Line MakeLine(double static_deg, double measured_deg) {
  Line l;
  l.p = test::WaterOil(kDx);
  l.p.domain_min = Vec2(0, 0);
  l.p.domain_max = Vec2(40 * kDx, 40 * kDx);
  l.p.walls[kBottom].present = true;
  l.p.walls[kBottom].contact_angle_deg = static_deg;
  l.p.contact_model = ContactModel::kForce;
  l.s.Resize(6, 6);
  for (int i = 0; i < 6; ++i) {
    l.s.pos[i] = Vec2((10 + i % 3) * kDx, (0.5 + i / 3) * kDx);
    l.s.mass[i] = 1000 * kDx * kDx;
    l.s.volume[i] = kDx * kDx;
    l.s.rho[i] = 1000;
    l.s.phase[i] = 0;
    l.s.reliable[i] = 1;
    l.s.normal[i] = Vec2(1.0 / (2 * l.p.h()) * (1 + 0.1 * i), 0);
    l.s.cbar[i] = 0.5;
  }
  l.line.side = kBottom;
  l.line.lo = 10 * kDx;
  l.line.hi = 12 * kDx;
  l.line.measured_deg = measured_deg;
  l.line.normal = Vec2(1, 0);
  l.line.advancing = Vec2(-1, 0);
  return l;
}

// The force added along the way the line advances, N/m.
double AddedForce(const Line& l, const State& before) {
  double f = 0;
  for (int i = 0; i < l.s.n_fluid; ++i)
    f += l.s.mass[i] * (l.s.accel[i] - before.accel[i]).dot(l.line.advancing);
  return f;
}

TEST(ContactLineForce, ClosedWindowGivesTheUnbalancedYoungForce) {
  for (const auto& [theta_s, theta_d] : {std::pair{60.0, 90.0}, std::pair{120.0, 100.0}}) {
    Line l = MakeLine(theta_s, theta_d);
    const State before = l.s;
    std::vector<ContactLine> lines = {l.line};
    ApplyContactLineForce(l.p, Kernel2D(l.p.h()), 1e-7, lines, l.s);
    const double young = l.p.sigma * (std::cos(theta_s * kDeg) - std::cos(theta_d * kDeg));
    EXPECT_NEAR(AddedForce(l, before), young, 1e-12 * l.p.sigma);
    EXPECT_NEAR(lines[0].force, young, 1e-12 * l.p.sigma);
  }
}

// A line moving at U with no Young force: the friction -zeta U_end, U_end the speed after the
// step's second half kick, so however large zeta is the line slows and never turns back.
TEST(ContactLineForce, LineFrictionIsTakenAtTheStepsEndSpeed) {
  for (const double zeta : {0.03, 3.0, 3e6}) {
    Line l = MakeLine(70, 70);
    l.p.line_friction = zeta;
    for (Vec2& v : l.s.vel) v = Vec2(-0.1, 0);  // advancing at 0.1 m/s
    const State before = l.s;
    std::vector<ContactLine> lines = {l.line};
    const double dt = 1e-7;
    ApplyContactLineForce(l.p, Kernel2D(l.p.h()), dt, lines, l.s);
    EXPECT_NEAR(lines[0].speed, 0.1, 1e-12);
    double end = 0;  // the weighted end speed, as the force law defines the line's
    const double f = AddedForce(l, before);
    double inv_mass = 0;
    std::vector<double> w(6);
    double total = 0;
    for (int i = 0; i < 6; ++i) {
      const double d = l.s.pos[i].y();
      w[i] = l.s.volume[i] * l.s.normal[i].norm() * Kernel2D(l.p.h()).W(d);
      total += w[i];
    }
    for (int i = 0; i < 6; ++i) {
      w[i] /= total;
      inv_mass += w[i] * w[i] / l.s.mass[i];
      end += w[i] * (l.s.vel[i] + 0.5 * dt * l.s.accel[i]).dot(l.line.advancing);
    }
    EXPECT_NEAR(f, -zeta * end, 1e-9 * std::abs(f)) << zeta;
    EXPECT_GT(end, 0) << zeta;
    EXPECT_LT(end, 0.1) << zeta;
    EXPECT_NEAR(end, 0.1 / (1 + 0.5 * dt * zeta * inv_mass), 1e-12) << zeta;
  }
}

// The line's speed is its contact point's: particles running along the interface (down onto
// the wall, as they do under a spreading drop) do not move the point where it meets the wall;
// the interface carried along the wall does. Normals at 60 degrees to the wall.
TEST(ContactLineForce, TheLineSpeedIsTheSpeedOfItsContactPoint) {
  const double theta = 60 * kDeg;
  const Vec2 n(std::sin(theta), std::cos(theta));  // into the main phase, to the right
  const Vec2 along_interface(-n.y(), n.x());
  for (const auto& [velocity, expected] :
       {std::pair{Vec2(0.3 * along_interface), 0.0}, std::pair{Vec2(-0.1, 0), 0.1},
        std::pair{Vec2(Vec2(-0.1, 0) + 0.3 * along_interface), 0.1}}) {
    Line l = MakeLine(70, 70);
    for (int i = 0; i < 6; ++i) {
      l.s.normal[i] = l.s.normal[i].norm() * n;
      l.s.vel[i] = velocity;
    }
    std::vector<ContactLine> lines = {l.line};
    ApplyContactLineForce(l.p, Kernel2D(l.p.h()), 1e-7, lines, l.s);
    EXPECT_NEAR(lines[0].speed, expected, 1e-12) << velocity.transpose();
  }
}

// Window [40, 80] around a static 60: a line at rest at 70 degrees with a load along the wall
// inside the cap is held, each of its particles stopped; a load beyond the cap gets the cap,
// sigma (cos theta_A - cos theta_d), and the line moves.
TEST(ContactLineForce, TheWindowHoldsUpToItsCapAndGivesTheCapBeyond) {
  const double dt = 1e-7;
  const auto with_load = [&](double load) {  // N/m on the line's particles, along -x
    Line l = MakeLine(60, 70);
    l.p.walls[kBottom].advancing_angle_deg = 80;
    l.p.walls[kBottom].receding_angle_deg = 40;
    for (int i = 0; i < 6; ++i) l.s.accel[i] = Vec2(-load / 6 / l.s.mass[i], 0);
    return l;
  };
  const double sigma = test::WaterOil(kDx).sigma;
  const double cap_advancing = sigma * (std::cos(80 * kDeg) - std::cos(70 * kDeg));  // < 0
  {
    Line l = with_load(0.5 * -cap_advancing);
    std::vector<ContactLine> lines = {l.line};
    ApplyContactLineForce(l.p, Kernel2D(l.p.h()), dt, lines, l.s);
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(l.s.accel[i].x(), 0, 1e-9) << i;
    EXPECT_NEAR(lines[0].force, 0.5 * cap_advancing, 1e-12);
  }
  {
    Line l = with_load(2 * -cap_advancing);
    const State before = l.s;
    std::vector<ContactLine> lines = {l.line};
    ApplyContactLineForce(l.p, Kernel2D(l.p.h()), dt, lines, l.s);
    EXPECT_NEAR(AddedForce(l, before), cap_advancing, 1e-12);
    double net = 0;
    for (int i = 0; i < 6; ++i) net += l.s.mass[i] * l.s.accel[i].x();
    EXPECT_LT(net, 0);  // still pushed along -x: the line advances
  }
}

// surface.wall_support: the surface force's push into the wall is taken off the line's
// particles closer to it than dx / 2, and only there; a pull away from it and the components
// along it are left alone.
TEST(ContactLineForce, TheWallCarriesThePushOnTheLinesSunkParticles) {
  for (const bool support : {false, true}) {
    Line l = MakeLine(60, 60);  // no Young force: only the support changes accel
    l.p.wall_support = support;
    l.s.pos[0].y() = 0.3 * kDx;  // sunk, pressed in
    l.s.pos[1].y() = 0.2 * kDx;  // sunk, pulled out
    const double a = 1e5;
    for (int i = 0; i < 6; ++i) {
      l.s.accel_surface[i] = Vec2(0.5 * a, i == 1 ? a : -a);
      l.s.accel[i] = l.s.accel_surface[i] + Vec2(0, -10.0);
    }
    const State before = l.s;
    std::vector<ContactLine> lines = {l.line};
    ApplyContactLineForce(l.p, Kernel2D(l.p.h()), 0, lines, l.s);
    for (int i = 0; i < 6; ++i) {
      const bool carried = support && i == 0;
      EXPECT_DOUBLE_EQ(l.s.accel_surface[i].y(), carried ? 0 : before.accel_surface[i].y()) << i;
      EXPECT_DOUBLE_EQ(l.s.accel[i].y(), carried ? -10.0 : before.accel[i].y()) << i;
      EXPECT_NEAR(l.s.accel[i].x(), before.accel[i].x(), 1e-9 * a) << i;
    }
  }
}

}  // namespace
}  // namespace droplab
