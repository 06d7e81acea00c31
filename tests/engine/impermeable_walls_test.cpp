// Impermeable walls (wall_boundary.h, KeepOutOfWalls): a particle that crosses a wall's surface
// is put back on it with its velocity into the wall taken off; one on the fluid's side is left
// alone.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>

#include "engine/setup.h"
#include "engine/solver.h"
#include "engine/wall_boundary.h"
#include "support/test_cases.h"

namespace droplab {
namespace {

Params WalledBox(double dx) {
  Params p = test::WaterOil(dx);
  p.domain_min = Vec2::Zero();
  p.domain_max = Vec2(0.1e-3, 0.1e-3);
  for (WallSpec& w : p.walls) w = {true, 5, 90.0};
  FillRegion water;
  water.phase = 0;
  water.min = p.domain_min;
  water.max = p.domain_max;
  p.fills = {water};
  p.sound_speed = 20;
  p.sigma = 0;
  return p;
}

TEST(ImpermeableWalls, APastTheSurfaceParticleIsPutBackOnItAndKeepsItsSpeedAlongIt) {
  Params p = WalledBox(5e-6);
  p.impermeable_walls = true;
  Vec2 x(0.05e-3, -0.3e-6), v(0.2, -1.0);
  KeepOutOfWalls(p, x, v);
  EXPECT_EQ(x, Vec2(0.05e-3, 0.0));
  EXPECT_EQ(v, Vec2(0.2, 0.0));
  // Past the right wall and the lid at once, moving out of both: back in the corner.
  x = Vec2(0.1e-3 + 1e-7, 0.1e-3 + 2e-7);
  v = Vec2(0.5, 0.3);
  KeepOutOfWalls(p, x, v);
  EXPECT_EQ(x, Vec2(0.1e-3, 0.1e-3));
  EXPECT_EQ(v, Vec2(0.0, 0.0));
  // Past the surface but already moving back: the speed away from the wall is kept.
  x = Vec2(-1e-7, 0.05e-3);
  v = Vec2(0.4, 0.1);
  KeepOutOfWalls(p, x, v);
  EXPECT_EQ(x, Vec2(0.0, 0.05e-3));
  EXPECT_EQ(v, Vec2(0.4, 0.1));
  // On the fluid's side nothing changes; nor on an open side.
  x = Vec2(1e-9, 0.05e-3);
  v = Vec2(-3.0, 0.0);
  KeepOutOfWalls(p, x, v);
  EXPECT_EQ(x, Vec2(1e-9, 0.05e-3));
  EXPECT_EQ(v, Vec2(-3.0, 0.0));
  p.walls[kBottom].present = false;
  x = Vec2(0.05e-3, -1e-6);
  v = Vec2(0.0, -1.0);
  KeepOutOfWalls(p, x, v);
  EXPECT_EQ(x, Vec2(0.05e-3, -1e-6));
  EXPECT_EQ(v, Vec2(0.0, -1.0));
}

// A first-layer particle thrown at the floor at 8 m/s (0.4 of the sound speed) crosses the
// floor's surface against the wall particles' pressure; with impermeable walls no particle does
// and the run goes on.
std::optional<std::string> ThrowAtTheFloor(bool impermeable) {
  Params p = WalledBox(5e-6);
  p.impermeable_walls = impermeable;
  State s = BuildInitialState(p);
  int k = -1;
  for (int i = 0; i < s.n_fluid; ++i)
    if (s.pos[i].y() < p.dx && std::abs(s.pos[i].x() - 0.05e-3) < 0.5 * p.dx) k = i;
  if (k < 0) return "no first-layer particle under the box's middle";
  s.vel[k] = Vec2(0.0, -8.0);
  Solver solver(p, s);
  while (solver.state().time < 2e-6) {
    if (auto err = solver.Step(2e-6)) return err;
    for (int i = 0; i < solver.state().n_fluid; ++i)
      if (solver.state().pos[i].y() < p.domain_min.y()) return "a particle is past the floor";
  }
  return std::nullopt;
}

TEST(ImpermeableWalls, AParticleThrownAtTheFloorStaysOutOfIt) {
  EXPECT_TRUE(ThrowAtTheFloor(false).has_value());
  const auto err = ThrowAtTheFloor(true);
  EXPECT_FALSE(err.has_value()) << *err;
}

}  // namespace
}  // namespace droplab
