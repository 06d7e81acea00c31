// The CSF force summed over the particles (engine/surface_tension.h), against what a sharp
// interface of tension sigma would exert, on still lattice states: a flat layer (no net force),
// a disc (sigma / R over its perimeter: the Laplace jump) and an ellipse (the work of the force
// on the drop's n = 2 mode, the stiffness that sets its period).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "app/case/case_file.h"
#include "engine/diagnostics.h"
#include "engine/setup.h"
#include "engine/solver.h"
#include "support/test_paths.h"

namespace droplab {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kR = 0.06e-3, kCentre = 0.24e-3;

Params FreeDrop(const std::vector<std::string>& shape) {
  std::vector<std::string> set = {"domain.x_max=0.48e-3", "domain.y_max=0.48e-3",
                                  "fill.0.x_max=0.48e-3", "fill.0.y_max=0.48e-3",
                                  "fill.1.centre_x=0.24e-3", "fill.1.centre_y=0.24e-3"};
  set.insert(set.end(), shape.begin(), shape.end());
  return LoadCase(test::CasePath("free_drop"), set).params;
}

TEST(SurfaceForce, FlatLayerFeelsNoNetForce) {
  const Params p = FreeDrop({"fill.1.shape=rectangle", "fill.1.x_min=0", "fill.1.x_max=0.48e-3",
                             "fill.1.y_min=0.16e-3", "fill.1.y_max=0.32e-3"});
  const Solver solver(p, BuildInitialState(p));
  const State& s = solver.state();
  double largest = 0;
  for (int i = 0; i < s.n_fluid; ++i)
    largest = std::max(largest, s.mass[i] * s.accel_surface[i].norm());
  // Curvature 0: the force of a flat interface vanishes particle by particle, not only in sum.
  EXPECT_LT(largest, 1e-9 * p.sigma);
}

TEST(SurfaceForce, DiscIsPulledInBySigmaOverRAlongItsPerimeter) {
  const Params p = FreeDrop({});
  const Solver solver(p, BuildInitialState(p));
  const State& s = solver.state();
  double inward = 0;
  for (int i = 0; i < s.n_fluid; ++i) {
    const Vec2 x = s.pos[i] - Vec2(kCentre, kCentre);
    inward -= s.mass[i] * s.accel_surface[i].dot(x.normalized());
  }
  // A sharp interface: sigma / R times 2 pi R. Measured 0.9947; bound 1 %.
  EXPECT_NEAR(inward / (2 * kPi * p.sigma), 1.0, 0.01);
}

// The ellipse of semi-axes R (1 + q), R / (1 + q), q = 0.1, and the mode's velocity field:
// u = (x, -y) inside, grad(-R^4 / 2 r^-2 cos 2 theta) outside (potential flow, normal velocity
// continuous at r = R). A sharp interface does work -dE/dq (1 + q) on it, E = sigma times the
// perimeter, which is 0.953 x 3 pi sigma R q at q = 0.1 (the ellipse's own nonlinearity, by
// quadrature); q is read back from the lattice shape's deformation (0.097).
TEST(SurfaceForce, EllipseModeWorkIsPinnedBelowTheSharpInterfaces) {
  const Params p = FreeDrop({"fill.1.shape=ellipse", "fill.1.radius_x=0.066e-3",
                             "fill.1.radius_y=0.05454545e-3"});
  const Solver solver(p, BuildInitialState(p));
  const State& s = solver.state();
  const double D = Measure(solver).Get("deformation");
  const double q_lattice = std::pow((1 + D) / (1 - D), 0.25) - 1;
  double work = 0;
  for (int i = 0; i < s.n_fluid; ++i) {
    const Vec2 x = s.pos[i] - Vec2(kCentre, kCentre);
    const double r2 = x.squaredNorm(), X = x.x(), Y = x.y();
    Vec2 u(X, -Y);
    if (r2 >= kR * kR) {
      const double B = -std::pow(kR, 4) / 2, r4 = r2 * r2, r6 = r4 * r2;
      u = B * Vec2(2 * X / r4 - 4 * X * (X * X - Y * Y) / r6,
                   -2 * Y / r4 - 4 * Y * (X * X - Y * Y) / r6);
    }
    work += s.mass[i] * s.accel_surface[i].dot(u);
  }
  const double sharp = -0.953 * 3 * kPi * p.sigma * kR * q_lattice;
  RecordProperty("work_over_sharp", std::to_string(work / sharp));
  // Measured 0.901: the force does 10 % less work on the mode than a sharp interface, which
  // would make the n = 2 period 5 % long; the oscillation runs measure 6.5 % (README,
  // Convergence). Pinned: measured plus 2 points either way.
  EXPECT_NEAR(work / sharp, 0.901, 0.02);
}

}  // namespace
}  // namespace droplab
