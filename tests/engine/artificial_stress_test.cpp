// The artificial stress and a smooth pressure field (momentum.h): in the paper's form it adds
// eps beta of the pressure gradient's force, beta = 0.293 the lattice share of f^4 at
// h = 1.5 dx; in the gradient-free form it adds none.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/momentum.h"
#include "engine/setup.h"
#include "engine/solver.h"
#include "support/test_cases.h"

namespace droplab {
namespace {

// Water at rest in a periodic box with P = P0 + P1 sin(2 pi x / L); returns the least-squares
// ratio of the computed x acceleration to the continuum -dP/dx / rho.
double PressureForceRatio(double eps, bool gradient_free) {
  const double dx = 5e-6, size = 0.3e-3, P0 = 1000, P1 = 100;
  Params p = test::OilDiscInWater(dx, size, dx / 4);  // a disc too small to hold a particle
  p.sigma = 0;
  p.artificial_stress = eps;
  p.artificial_stress_gradient_free = gradient_free;
  State s = BuildInitialState(p);
  const double B = p.TaitB(), k = 2 * std::numbers::pi / size;
  double num = 0, den = 0;
  std::vector<double> expected(s.n_fluid);
  for (int i = 0; i < s.n_fluid; ++i) {
    EXPECT_EQ(s.phase[i], 0);
    const double x = s.pos[i].x();
    const double P = P0 + P1 * std::sin(k * x);
    s.rho[i] = 1000 * std::pow(P / B + 1, 1.0 / 7);
    s.mass[i] = 1000 * dx * dx;
    expected[i] = -P1 * k * std::cos(k * x) / s.rho[i];
  }
  const Solver solver(p, s);  // evaluates the forces of this state
  for (int i = 0; i < s.n_fluid; ++i) {
    num += solver.state().accel[i].x() * expected[i];
    den += expected[i] * expected[i];
  }
  return num / den;
}

TEST(ArtificialStress, LatticeShareOfTheWeight) {
  // sum f^4 x . grad W / sum x . grad W over the square lattice at h = 1.5 dx.
  const Kernel2D kernel(1.5e-6);
  EXPECT_NEAR(ArtificialStressGradientShare(kernel, 1e-6), 0.2927, 5e-5);
}

TEST(ArtificialStress, GradientFreeFormLeavesASmoothPressureForceAlone) {
  const double bare = PressureForceRatio(0, true);
  // The SPH gradient's own error on this lattice and sine: measured 0.9954.
  EXPECT_NEAR(bare, 1.0, 0.01);
  // With the stress on it moves by 1.2e-4 (measured; bound 1e-3) ...
  EXPECT_NEAR(PressureForceRatio(0.2, true) / bare, 1.0, 1e-3);
  // ... where the paper's form adds eps beta = 0.2 x 0.2927 = 5.85 % (P > 0 everywhere here;
  // measured 5.87 %).
  EXPECT_NEAR(PressureForceRatio(0.2, false) / bare, 1.0 + 0.2 * 0.2927, 1e-3);
}

}  // namespace
}  // namespace droplab
