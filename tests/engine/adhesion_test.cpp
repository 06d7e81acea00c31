// Brackbill's contact-angle turn of the normal: its limits, and |n| kept.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/wall_adhesion.h"

namespace droplab {
namespace {

Vec2 Turn(const Vec2& n, const Vec2& nw, double deg) {
  const double t = deg * std::numbers::pi / 180;
  return TurnToContactAngle(n, nw, std::cos(t), std::sin(t));
}

// A bottom wall: nhat_w points into it, (0, -1). The computed normal leans left and up.
const Vec2 kWall(0, -1);
const Vec2 kNormal(-3.0, 4.0);  // |n| = 5, in-wall direction (-1, 0)

TEST(ContactAngle, ZeroDegreesGivesTheWallNormal) {
  const Vec2 n = Turn(kNormal, kWall, 1e-9);
  EXPECT_NEAR(n.x(), 0.0, 1e-9);
  EXPECT_NEAR(n.y(), -5.0, 1e-9);
}

TEST(ContactAngle, NinetyDegreesKeepsTheInWallDirection) {
  const Vec2 n = Turn(kNormal, kWall, 90);
  EXPECT_NEAR(n.x(), -5.0, 1e-12);
  EXPECT_NEAR(n.y(), 0.0, 1e-12);
}

TEST(ContactAngle, HundredEightyDegreesGivesMinusTheWallNormal) {
  const Vec2 n = Turn(kNormal, kWall, 180 - 1e-9);
  EXPECT_NEAR(n.x(), 0.0, 1e-9);
  EXPECT_NEAR(n.y(), 5.0, 1e-9);
}

TEST(ContactAngle, SixtyDegreesOnALeftWallKeepsTheModulus) {
  const Vec2 nw(-1, 0), n0(0.3, -0.7);
  const Vec2 n = Turn(n0, nw, 60);
  EXPECT_NEAR(n.norm(), n0.norm(), 1e-12);
  EXPECT_NEAR(n.normalized().dot(nw), 0.5, 1e-12);        // cos 60
  EXPECT_NEAR(n.normalized().dot(Vec2(0, -1)), std::sqrt(3.0) / 2, 1e-12);
}

TEST(ContactAngle, NormalAlongTheWallNormalIsLeftAlone) {
  const Vec2 n = Turn(Vec2(0, -2), kWall, 60);
  EXPECT_EQ(n, Vec2(0, -2));
}

}  // namespace
}  // namespace droplab
