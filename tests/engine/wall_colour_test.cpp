// The wall colour rule (wall_adhesion.h) continues a straight interface into the wall at the
// contact angle: every wall particle gets the main-phase fraction of its cell on the continued
// line, whatever the angle. The fluid's cbar here is an exact linear ramp across a line that
// meets the left wall of the tank at theta through the water, so the fit that reads it is exact
// and the colours must match to round-off.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

#include "app/case/case_file.h"
#include "engine/colour_fit.h"
#include "engine/setup.h"
#include "engine/solver.h"
#include "engine/wall_adhesion.h"
#include "support/test_paths.h"

namespace droplab {
namespace {

void CheckContinuedLine(double theta_deg) {
  const Params p =
      LoadCase(test::CasePath("tank"), {"surface.contact_angle=" + std::to_string(theta_deg)})
          .params;
  const double theta = theta_deg * std::numbers::pi / 180, dx = p.dx;
  // Water below the line; the line leaves the wall at mid-height, far from the corners.
  const Vec2 contact(0.0, 1.5e-3);
  const Vec2 to_main(-std::cos(theta), -std::sin(theta));
  const auto distance = [&](const Vec2& x) { return to_main.dot(x - contact); };
  State s = BuildInitialState(p);
  for (int i = 0; i < s.n_fluid; ++i) s.cbar[i] = 0.5 + distance(s.pos[i]) / (3 * dx);
  const Solver solver(p, std::move(s), /*resume=*/true);
  State walls = solver.state();
  WallReadings readings;
  AssignWallColour(p, solver.kernel(), solver.neighbours(), walls, walls.colour, readings);

  int checked = 0, partial = 0;
  for (int k = 0; k < walls.n_wall(); ++k) {
    const Vec2& x = walls.pos[walls.n_fluid + k];
    const bool near_contact = -x.x() <= 2 * p.h() && std::abs(x.y() - contact.y()) <= 8 * dx;
    if (walls.wall_side[k] != kLeft || !near_contact) continue;
    const double expected = std::clamp(0.5 + distance(x) / dx, 0.0, 1.0);
    EXPECT_NEAR(walls.colour[walls.n_fluid + k], expected, 1e-9)
        << "wall particle at (" << x.x() / dx << ", " << (x.y() - contact.y()) / dx
        << ") spacings from the contact point, " << theta_deg << " degrees";
    ++checked;
    if (expected > 0 && expected < 1) ++partial;
  }
  // Three layers within 2h, 16 rows; the line cuts some cells of each layer.
  EXPECT_EQ(checked, 3 * 16);
  EXPECT_GE(partial, 3);
}

TEST(WallColour, ContinuesTheInterfaceAt30Degrees) { CheckContinuedLine(30); }
TEST(WallColour, ContinuesTheInterfaceAt60Degrees) { CheckContinuedLine(60); }
TEST(WallColour, ContinuesTheInterfaceAt120Degrees) { CheckContinuedLine(120); }

TEST(WallColour, CellMarksSkipOnlyFitsThatGiveZero) {
  // The wall colour rule skips the fit where no marked cell is near (colour_fit.h). Across the
  // spreading drop, walls and the space outside, the fit with marks must be the fit without,
  // bit for bit, and both kinds of point must occur.
  Solver solver(LoadCase(test::CasePath("wetting")).params);
  for (int k = 0; k < 20; ++k) ASSERT_FALSE(solver.Step(1.0).has_value());
  const State& s = solver.state();
  const CellGrid& grid = solver.grid();
  const std::vector<std::uint8_t> marks =
      grid.MarkCells([&](int j) { return !s.is_wall(j) && s.cbar[j] != 0; });
  const Params& p = solver.params();
  const double h = p.h();
  int skipped = 0, fitted = 0, empty = 0;
  for (double y = p.domain_min.y() - 8 * p.dx; y < p.domain_max.y() + 8 * p.dx; y += 0.7 * p.dx)
    for (double x = p.domain_min.x() - 8 * p.dx; x < p.domain_max.x() + 8 * p.dx; x += 0.7 * p.dx) {
      const Vec2 at(x, y);
      const auto plain = FitColour(s, grid, solver.kernel(), h, at);
      const auto marked = FitColour(s, grid, solver.kernel(), h, at, &marks);
      ASSERT_EQ(plain.has_value(), marked.has_value()) << "at (" << x << ", " << y << ")";
      if (!plain) {
        ++empty;
        continue;
      }
      EXPECT_EQ(std::memcmp(&plain->value, &marked->value, sizeof(double)), 0);
      EXPECT_EQ(plain->gradient, marked->gradient);
      ++(grid.AnyMarkedNear(marks, at) ? fitted : skipped);
    }
  EXPECT_GT(skipped, 1000);
  EXPECT_GT(fitted, 100);
  EXPECT_GT(empty, 100);
}

}  // namespace
}  // namespace droplab
