// CSPM gives the exact gradient of a linear field on a truncated, irregular neighbourhood.
#include "engine/cspm.h"

#include <gtest/gtest.h>

#include <random>

#include "engine/kernel.h"

namespace droplab {
namespace {

TEST(Cspm, ExactForLinearFieldOnTruncatedIrregularNeighbourhood) {
  const double dx = 1.0;
  const Kernel2D k(1.5 * dx);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.3 * dx, 0.3 * dx);
  const Vec2 g_true(2.5, -1.25);
  const auto f = [&](const Vec2& x) { return 4.0 + g_true.dot(x); };
  const Vec2 xi(0.1, 0.05);
  Mat2 M = Mat2::Zero();
  Vec2 b = Vec2::Zero();
  int count = 0;
  for (int j = -3; j <= 0; ++j) {  // only the half plane y <= 0: a free surface above
    for (int i = -3; i <= 3; ++i) {
      const Vec2 xj(i * dx + jitter(rng), j * dx + jitter(rng));
      const Vec2 xij = xi - xj;
      const double r = xij.norm();
      if (r == 0 || r >= k.support()) continue;
      const Vec2 grad = xij * (k.dWdr(r) / r);
      const double v = dx * dx;
      M -= v * xij * grad.transpose();
      b += v * (f(xj) - f(xi)) * grad;
      ++count;
    }
  }
  ASSERT_GT(count, 8);
  const Vec2 g = CspmGradient(M, b);
  EXPECT_NEAR(g.x(), g_true.x(), 1e-12);
  EXPECT_NEAR(g.y(), g_true.y(), 1e-12);
  // The uncorrected estimate is far off on this neighbourhood: the correction matters.
  EXPECT_GT((b - g_true).norm(), 0.2 * g_true.norm());
}

}  // namespace
}  // namespace droplab
