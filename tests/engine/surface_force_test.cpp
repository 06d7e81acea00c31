// The surface force of each formulation (engine/surface_tension.h, surface.force) summed over the
// particles, against what a sharp interface of tension sigma would exert, on still lattice states:
// a flat layer (no net force), a disc (the pull inwards: sigma / R over the perimeter for CSF,
// half of it for the traceless stress), an ellipse (the work of the force on the drop's n = 2
// mode, the stiffness that sets its period), and a free drop's total momentum over a run.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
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

Params FreeDrop(const std::string& force, std::vector<std::string> set) {
  set.insert(set.end(), {"domain.x_max=0.48e-3", "domain.y_max=0.48e-3", "fill.0.x_max=0.48e-3",
                         "fill.0.y_max=0.48e-3", "fill.1.centre_x=0.24e-3",
                         "fill.1.centre_y=0.24e-3", "surface.force=" + force});
  return LoadCase(test::CasePath("free_drop"), set).params;
}

class SurfaceForce : public ::testing::TestWithParam<const char*> {};

TEST_P(SurfaceForce, FlatLayerFeelsNoNetForce) {
  const Params p =
      FreeDrop(GetParam(), {"fill.1.shape=rectangle", "fill.1.x_min=0", "fill.1.x_max=0.48e-3",
                            "fill.1.y_min=0.16e-3", "fill.1.y_max=0.32e-3"});
  const Solver solver(p, BuildInitialState(p));
  const State& s = solver.state();
  Vec2 total = Vec2::Zero();
  double largest = 0;
  for (int i = 0; i < s.n_fluid; ++i) {
    total += s.mass[i] * s.accel_surface[i];
    largest = std::max(largest, s.mass[i] * s.accel_surface[i].norm());
  }
  // Summed over the layer's two interfaces, 0.96 mm long: round-off of the largest particle force.
  EXPECT_LT(total.norm(), 1e-12 * p.sigma);
  // CSF: curvature 0, so the force vanishes particle by particle. The traceless stress keeps
  // -sigma grad|grad cbar| / 2 across the band, a gradient that the pressure takes up.
  if (p.surface_force == SurfaceForceKind::kCsf) {
    EXPECT_LT(largest, 1e-9 * p.sigma);
  }
}

TEST_P(SurfaceForce, DiscIsPulledInAsTheContinuumForceIs) {
  const Params p = FreeDrop(GetParam(), {});
  const Solver solver(p, BuildInitialState(p));
  const State& s = solver.state();
  double inward = 0;
  for (int i = 0; i < s.n_fluid; ++i) {
    const Vec2 x = s.pos[i] - Vec2(kCentre, kCentre);
    inward -= s.mass[i] * s.accel_surface[i].dot(x.normalized());
  }
  // sigma kappa grad C pulls sigma / R times 2 pi R. The traceless stress is that less
  // sigma grad|grad C| / 2, whose inward pull over the disc is -(sigma / 2) int |grad C| dr dtheta
  // = -pi sigma: half. Measured 0.9947 and 0.4970; bound 1 % of the CSF's pull.
  const double expected = p.surface_force == SurfaceForceKind::kCsf ? 1.0 : 0.5;
  EXPECT_NEAR(inward / (2 * kPi * p.sigma), expected, 0.01);
}

// The perimeter of the ellipse of semi-axes R (1 + q), R / (1 + q), by the midpoint rule.
double Perimeter(double q) {
  const double a = kR * (1 + q), b = kR / (1 + q);
  const int n = 20000;
  double sum = 0;
  for (int k = 0; k < n; ++k) {
    const double t = 2 * kPi * (k + 0.5) / n;
    sum += std::hypot(a * std::sin(t), b * std::cos(t));
  }
  return sum * 2 * kPi / n;
}

// The work of the surface force on the n = 2 mode's velocity field, u = (x, -y) inside and
// grad(-R^4 / 2 r^-2 cos 2 theta) outside (potential flow, normal velocity continuous at r = R),
// over a sharp interface's, -sigma dP/dq (1 + q) (u stretches the semi-axis R (1 + q) at the
// rate R (1 + q)), q read back from the lattice shape's deformation.
std::string Number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  return buf;
}

double EllipseWorkOverSharp(const std::string& force, const char* dx, double e) {
  const Params p = FreeDrop(force, {"fill.1.shape=ellipse", std::string("particles.dx=") + dx,
                                    "fill.1.radius_x=" + Number(kR * (1 + e)),
                                    "fill.1.radius_y=" + Number(kR / (1 + e))});
  const Solver solver(p, BuildInitialState(p));
  const State& s = solver.state();
  const double D = Measure(solver).Get("deformation");
  const double q = std::pow((1 + D) / (1 - D), 0.25) - 1;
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
  const double dq = 1e-5;
  const double sharp = -p.sigma * (Perimeter(q + dq) - Perimeter(q - dq)) / (2 * dq) * (1 + q);
  return work / sharp;
}

struct WorkCase {
  const char* force;
  const char* dx;
  double e, measured;
};

// Measured on the lattice states: neither force does a sharp interface's work on the mode; both
// come closer at half dx (README, "Convergence", has what the periods do). Pinned: measured plus
// 2 points either way, a regression budget.
TEST(SurfaceForce, EllipseModeWorkIsPinnedAtTwoResolutionsAndAmplitudes) {
  for (const WorkCase& c :
       {WorkCase{"csf", "5e-6", 0.1, 0.8998}, WorkCase{"csf", "5e-6", 0.05, 0.8672},
        WorkCase{"csf", "2.5e-6", 0.1, 0.9124}, WorkCase{"csf", "2.5e-6", 0.05, 0.9341},
        WorkCase{"stress", "5e-6", 0.1, 0.8505}, WorkCase{"stress", "5e-6", 0.05, 0.8228},
        WorkCase{"stress", "2.5e-6", 0.1, 0.8845}, WorkCase{"stress", "2.5e-6", 0.05, 0.8898}}) {
    const double ratio = EllipseWorkOverSharp(c.force, c.dx, c.e);
    RecordProperty(std::string(c.force) + "_" + c.dx + "_" + std::to_string(c.e), Number(ratio));
    EXPECT_NEAR(ratio, c.measured, 0.02) << c.force << " dx " << c.dx << " e " << c.e;
  }
}

// The pair forces of the stress form are antisymmetric, as pressure, viscosity and the artificial
// stress are: in a periodic box with no walls the total momentum stays at round-off. CSF's force
// sigma kappa n is not a pair force; its drift is recorded.
TEST_P(SurfaceForce, FreeDropKeepsItsMomentum) {
  const Params p = FreeDrop(GetParam(), {"fill.1.shape=ellipse", "fill.1.radius_x=0.066e-3",
                                         "fill.1.radius_y=0.05454545e-3"});
  Solver solver(p, BuildInitialState(p));
  for (int k = 0; k < 200; ++k) ASSERT_FALSE(solver.Step(1.0).has_value());
  const State& s = solver.state();
  Vec2 momentum = Vec2::Zero();
  double scale = 0;
  for (int i = 0; i < s.n_fluid; ++i) {
    momentum += s.mass[i] * s.vel[i];
    scale += s.mass[i] * s.vel[i].norm();
  }
  RecordProperty("momentum_over_sum_of_magnitudes", Number(momentum.norm() / scale));
  if (p.surface_force == SurfaceForceKind::kStress) {
    EXPECT_LT(momentum.norm(), 1e-12 * scale);
  }
}

INSTANTIATE_TEST_SUITE_P(Forces, SurfaceForce, ::testing::Values("csf", "stress"));

}  // namespace
}  // namespace droplab
