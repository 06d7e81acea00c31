// The pair list holds exactly the pairs within 2h, across periodic edges, after particles move.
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

TEST(Neighbours, MatchBruteForceAcrossPeriodicEdgesAndAfterMoves) {
  Params p = test::OilDiscInWater(1.0, 20.0, 4.0);
  State s = BuildInitialState(p);
  const CubicSpline2D k(p.h());
  NeighbourList list(p, k.support());
  PairList pairs;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> step(-0.1, 0.1);
  for (int round = 0; round < 12; ++round) {
    list.Update(s, k, pairs);
    std::set<std::pair<int, int>> found;
    for (int i = 0; i < s.size(); ++i)
      for (int q = pairs.begin(i); q < pairs.end(i); ++q) {
        found.insert({i, pairs.j[q]});
        const double r = pairs.xij(s, i, q).norm();
        EXPECT_DOUBLE_EQ(pairs.w[q], k.W(r));
      }
    EXPECT_EQ(found, BruteForce(s, list.grid(), k.support())) << "round " << round;
    for (int i = 0; i < s.n_fluid; ++i) {
      s.pos[i] += Vec2(step(rng), step(rng));
      for (int a = 0; a < 2; ++a) s.pos[i][a] -= 20.0 * std::floor(s.pos[i][a] / 20.0);
    }
  }
  // Moves of 0.1 dx a round against a skin of 0.75 dx: some rounds reuse the candidates.
  EXPECT_LT(list.rebuilds(), 12);
  EXPECT_GT(list.rebuilds(), 1);
}

}  // namespace
}  // namespace droplab
