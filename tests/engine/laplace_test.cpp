// A free oil drop in water settles to the Laplace pressure jump sigma / R (2D).
#include <gtest/gtest.h>

#include <cstdio>

#include "engine/solver.h"
#include "support/test_cases.h"

namespace droplab {
namespace {

TEST(Laplace, FreeDropPressureJump) {
  const double dx = 5e-6, R = 0.06e-3, size = 0.3e-3;
  Params p = test::OilDiscInWater(dx, size, R);
  // Drag damps the acoustic ringing of the start, so one snapshot shows the static jump.
  p.damping_rate = 2e4;
  p.damping_until = 1;
  Solver solver(p);
  test::RunTo(solver, 0.1e-3);
  const State& s = solver.state();
  const Vec2 centre(size / 2, size / 2);
  double in = 0, out = 0;
  int n_in = 0, n_out = 0;
  for (int i = 0; i < s.n_fluid; ++i) {
    const double r = (s.pos[i] - centre).norm();
    if (r < 0.5 * R) in += s.pressure[i], ++n_in;
    if (r > R + 2 * p.h()) out += s.pressure[i], ++n_out;
  }
  const double jump = in / n_in - out / n_out, expected = test::kSigma / R;
  RecordProperty("pressure_jump_Pa", std::to_string(jump));
  std::printf("pressure jump %.2f Pa, sigma / R = %.2f Pa (%+.2f %%)\n", jump, expected,
              100 * (jump / expected - 1));
  // Measured: 837.2 Pa against 841.25, -0.49 %. The tolerance is that plus one percentage
  // point, so a regression of a percent or two fails.
  EXPECT_NEAR(jump, expected, (0.0049 + 0.01) * expected);
}

}  // namespace
}  // namespace droplab
