// A snapshot is a copy: it holds the state's values, flags walls, and does not follow the solver.
#include "engine/snapshot.h"

#include <gtest/gtest.h>

#include "support/test_cases.h"

namespace droplab {
namespace {

TEST(Snapshot, CopiesTheStateAndStaysPutWhileTheSolverSteps) {
  Params p = test::OilDiscInWater(5e-6, 0.1e-3, 0.02e-3);
  Solver solver(p);
  test::RunTo(solver, 2e-6);
  const Snapshot snap = TakeSnapshot(solver);
  const State& s = solver.state();
  ASSERT_EQ(snap.size(), s.size());
  EXPECT_EQ(snap.time, s.time);
  EXPECT_EQ(snap.n_fluid, s.n_fluid);
  for (int i = 0; i < s.size(); ++i) {
    EXPECT_EQ(snap.pos[i], s.pos[i]);
    EXPECT_EQ(snap.cbar[i], s.cbar[i]);
    EXPECT_EQ(snap.phase[i], s.phase[i]);
    EXPECT_EQ(snap.wall[i], s.is_wall(i) ? 1 : 0);
  }
  const Vec2 before = snap.pos[0];
  test::RunTo(solver, 4e-6);
  EXPECT_EQ(snap.pos[0], before);
  EXPECT_NE(solver.state().pos[0], before);
}

}  // namespace
}  // namespace droplab
