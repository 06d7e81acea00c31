// The transport velocity's push (engine/transport_velocity.h): none on a uniform lattice, a
// restoring one on a particle moved off its site, and apart for a pair crowded together; a still
// fluid stays still with it.
#include "engine/transport_velocity.h"

#include <gtest/gtest.h>

#include "engine/momentum.h"
#include "engine/setup.h"
#include "support/test_cases.h"

namespace droplab {
namespace {

constexpr double kDx = 5e-6, kPt = 5000;

struct Pushes {
  State state;
  std::vector<Vec2> a;
  double scale;  // p_t / (rho h): the push of a one-spacing hole, about
};

// The periodic box of water with an oil disc, `moved` applied to the state before the push.
template <class F>
Pushes PushOn(F moved) {
  const Params p = test::OilDiscInWater(kDx, 40 * kDx, 8 * kDx);
  Pushes r{BuildInitialState(p), {}, kPt / (test::kWaterRho * p.h())};
  EquationOfState(p, r.state);
  moved(r.state);
  const Kernel2D kernel(p.h());
  NeighbourList list(p, kernel.support());
  PairList pairs;
  list.Update(r.state, kernel, pairs);
  TransportAcceleration(pairs, kPt, r.state, r.a);
  return r;
}

int Nearest(const State& s, const Vec2& x) {
  int best = 0;
  for (int i = 1; i < s.n_fluid; ++i)
    if ((s.pos[i] - x).norm() < (s.pos[best] - x).norm()) best = i;
  return best;
}

TEST(TransportVelocity, NoPushOnAUniformLattice) {
  const Pushes r = PushOn([](State&) {});
  double largest = 0;
  for (const Vec2& a : r.a) largest = std::max(largest, a.norm());
  RecordProperty("largest", std::to_string(largest / r.scale));
  EXPECT_LT(largest, 1e-9 * r.scale);  // round-off of sums of opposite pairs
}

TEST(TransportVelocity, AParticleMovedOffItsSiteIsPushedBack) {
  int i = -1;
  const Pushes r = PushOn([&](State& s) {
    i = Nearest(s, Vec2(5.5 * kDx, 5.5 * kDx));  // in the water, far from the disc
    s.pos[i].x() += 0.2 * kDx;
  });
  RecordProperty("push", std::to_string(r.a[i].x() / r.scale));
  EXPECT_LT(r.a[i].x(), -0.01 * r.scale);
  EXPECT_LT(std::abs(r.a[i].y()), 1e-9 * r.scale);
}

TEST(TransportVelocity, APairCrowdedTogetherIsPushedApart) {
  int i = -1, j = -1;
  const Pushes r = PushOn([&](State& s) {
    i = Nearest(s, Vec2(5.5 * kDx, 5.5 * kDx));
    j = Nearest(s, Vec2(6.5 * kDx, 5.5 * kDx));
    s.pos[i].x() += 0.45 * kDx;
    s.pos[j].x() -= 0.45 * kDx;  // 0.1 dx apart
  });
  EXPECT_LT(r.a[i].x(), 0);
  EXPECT_GT(r.a[j].x(), 0);
  EXPECT_NEAR(r.a[i].x(), -r.a[j].x(), 1e-9 * r.scale);
}

TEST(TransportVelocity, AStillFluidStaysStill) {
  Params p = test::OilDiscInWater(kDx, 0.2e-3, 0.05e-3);
  p.sigma = 0;  // no surface force: nothing should move
  p.sound_speed = 20;
  p.transport_pressure = kPt;
  Solver solver(p);
  test::RunTo(solver, 20e-6);
  const State& s = solver.state();
  const State start = BuildInitialState(p);
  double moved = 0;
  for (int i = 0; i < s.n_fluid; ++i) moved = std::max(moved, (s.pos[i] - start.pos[i]).norm());
  RecordProperty("moved", std::to_string(moved / kDx));
  EXPECT_LT(moved, 1e-9 * kDx);
}

}  // namespace
}  // namespace droplab
