// A still two-phase fluid stays still in a walled box; momentum is conserved without walls.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/setup.h"
#include "engine/solver.h"
#include "support/test_cases.h"

namespace droplab {
namespace {

TEST(StillFluid, LayeredFluidInAWalledBoxStaysStill) {
  // Water below oil, a flat interface meeting every wall at 90 degrees: a state of rest.
  const double dx = 5e-6;
  Params p = test::WaterOil(dx);
  p.domain_min = Vec2::Zero();
  p.domain_max = Vec2(0.2e-3, 0.2e-3);
  for (WallSpec& w : p.walls) w = {true, 5, 90.0};
  FillRegion water, oil;
  water.phase = 0;
  water.min = p.domain_min;
  water.max = Vec2(0.2e-3, 0.1e-3);
  oil.phase = 1;
  oil.min = Vec2(0, 0.1e-3);
  oil.max = p.domain_max;
  p.fills = {water, oil};
  p.sound_speed = 20;
  Solver solver(p);
  test::RunTo(solver, 0.1e-3);  // Check() inside Step fails the run if a particle enters a wall
  const State& s = solver.state();
  double v_max = 0;
  for (int i = 0; i < s.n_fluid; ++i) v_max = std::max(v_max, s.vel[i].norm());
  // Bound: 1 % of the capillary speed sqrt(sigma / (rho L)) with L the box width, 0.5 m/s.
  const double bound = 0.01 * std::sqrt(test::kSigma / (test::kWaterRho * 0.2e-3));
  RecordProperty("max_speed", std::to_string(v_max));
  EXPECT_LT(v_max, bound);
}

Vec2 Momentum(const State& s) {
  Vec2 m = Vec2::Zero();
  for (int i = 0; i < s.n_fluid; ++i) m += s.mass[i] * s.vel[i];
  return m;
}

TEST(StillFluid, MomentumIsConservedInAPeriodicBox) {
  // Pressure, viscosity and artificial stress are antisymmetric in each pair, so the total
  // momentum changes by round-off only. (CSF surface tension is not pairwise, so sigma = 0.)
  const double dx = 5e-6;
  Params p = test::OilDiscInWater(dx, 0.2e-3, 0.05e-3);
  p.sigma = 0;
  State s = BuildInitialState(p);
  std::mt19937 rng(11);
  std::normal_distribution<double> v(0.0, 0.05);
  double scale = 0;
  for (int i = 0; i < s.n_fluid; ++i) {
    s.vel[i] = Vec2(v(rng), v(rng));
    scale += s.mass[i] * s.vel[i].norm();
  }
  Solver solver(p, s);
  const Vec2 before = Momentum(solver.state());
  test::RunTo(solver, 20e-6);
  const Vec2 after = Momentum(solver.state());
  EXPECT_LT((after - before).norm(), 1e-12 * scale);
}

}  // namespace
}  // namespace droplab
