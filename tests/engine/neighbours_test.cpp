// The pair list holds exactly the pairs within 2h, in ascending order, with their kernel values,
// across periodic edges, next to walls (whose pairs with each other are made once), after
// particles move.
#include "engine/neighbours.h"

#include <gtest/gtest.h>

#include <random>
#include <set>

#include "engine/setup.h"
#include "support/test_cases.h"

namespace droplab {
namespace {

std::set<std::pair<int, int>> BruteForce(const State& s, const CellGrid& g, double support) {
  std::set<std::pair<int, int>> pairs;
  for (int i = 0; i < s.size(); ++i)
    for (int j = 0; j < s.size(); ++j)
      if (i != j && g.Separation(s.pos[i], s.pos[j]).norm() < support) pairs.insert({i, j});
  return pairs;
}

// Moves the fluid particles up to 0.1 dx, `rounds` times, checking the pairs after each.
void CheckAgainstBruteForce(const Params& p, int rounds) {
  State s = BuildInitialState(p);
  const Kernel2D k(p.h());
  NeighbourList list(p, k.support());
  PairList pairs;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> step(-0.1, 0.1);
  for (int round = 0; round < rounds; ++round) {
    list.Update(s, k, pairs);
    std::set<std::pair<int, int>> found;
    for (int i = 0; i < s.size(); ++i)
      for (int q = pairs.begin(i); q < pairs.end(i); ++q) {
        found.insert({i, pairs.j[q]});
        if (q > pairs.begin(i)) {
          EXPECT_LT(pairs.j[q - 1], pairs.j[q]) << i;
        }
        double w, f;
        k.WAndGradFactor(pairs.xij(s, i, q).norm(), w, f);
        EXPECT_EQ(pairs.w[q], w) << i << " " << pairs.j[q];
        EXPECT_EQ(pairs.f[q], f) << i << " " << pairs.j[q];
      }
    EXPECT_EQ(found, BruteForce(s, list.grid(), k.support())) << "round " << round;
    for (int i = 0; i < s.n_fluid; ++i) {
      s.pos[i] += Vec2(step(rng), step(rng));
      for (int a = 0; a < 2; ++a)
        if (p.periodic[a]) s.pos[i][a] -= 20.0 * std::floor(s.pos[i][a] / 20.0);
    }
  }
  // Moves of 0.1 dx a round against a skin of 0.75 dx: some rounds reuse the candidates.
  EXPECT_LT(list.rebuilds(), rounds);
  EXPECT_GT(list.rebuilds(), 1);
}

TEST(Neighbours, MatchBruteForceAcrossPeriodicEdgesAndAfterMoves) {
  CheckAgainstBruteForce(test::OilDiscInWater(1.0, 20.0, 4.0), 12);
}

TEST(Neighbours, MatchBruteForceNextToWalls) {
  Params p = test::OilDiscInWater(1.0, 20.0, 4.0);
  p.periodic = {true, false};
  for (Side side : {kBottom, kTop}) p.walls[side] = {true, 4, 90};
  CheckAgainstBruteForce(p, 12);
}

}  // namespace
}  // namespace droplab
