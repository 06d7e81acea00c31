// A disc of the main phase: CSPM normals point inwards and the curvature is 1/R at the interface.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/solver.h"
#include "support/test_cases.h"

namespace droplab {
namespace {

TEST(Curvature, DiscOfMainPhase) {
  const double dx = 5e-6, R = 20 * dx;
  const Params p = test::OilDiscInWater(dx, 0.3e-3, R);
  const Solver solver(p);  // evaluates colour, normals and curvature of the initial state
  const State& s = solver.state();
  const Vec2 centre(0.15e-3, 0.15e-3);
  double sum = 0, worst_dot = 1;
  int n = 0;
  for (int i = 0; i < s.n_fluid; ++i) {
    const Vec2 d = s.pos[i] - centre;
    // Interface particles: the lattice rows on either side of r = R.
    if (std::abs(d.norm() - R) > dx) continue;
    ASSERT_TRUE(s.reliable[i]) << "particle at r = " << d.norm() / dx << " dx";
    sum += s.curvature[i];
    worst_dot = std::min(worst_dot, s.unit_normal[i].dot(-d.normalized()));
    ++n;
  }
  ASSERT_GT(n, 100);
  const double mean = sum / n;
  RecordProperty("mean_curvature_times_R", std::to_string(mean * R));
  EXPECT_NEAR(mean * R, 1.0, 0.05) << "mean over " << n << " interface particles";
  // Inward: within 25 degrees of the exact inward normal everywhere on the lattice disc.
  EXPECT_GT(worst_dot, std::cos(25.0 * 3.14159265358979 / 180));
}

}  // namespace
}  // namespace droplab
