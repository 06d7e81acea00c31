#pragma once
#include "params.h"
#include "vec.h"

namespace droplab {

// A wall as the drop diagnostics and the hysteresis model measure along it: the axis across it
// (0: x, 1: y), the coordinate of its surface, the sign that points from it into the fluid, and
// the sign of "right" along it as seen with the picture turned so that the wall is the floor
// (bottom +x, top -x, left -y, right +y).
struct WallFrame {
  int across = 1;
  double surface = 0;
  double inward = 1;
  double rightward = 1;
  int along() const { return 1 - across; }
  double Distance(const Vec2& q) const { return inward * (q[across] - surface); }
  bool Within(const Vec2& q, double d) const {
    return inward > 0 ? q[across] < surface + d : q[across] > surface - d;
  }
  double U(const Vec2& q) const { return rightward * q[along()]; }  // "left" is smaller
  Vec2 IntoWall() const {  // unit, across the wall, out of the fluid
    Vec2 v = Vec2::Zero();
    v[across] = -inward;
    return v;
  }
  Vec2 At(double along_coord, double across_coord) const {
    Vec2 q;
    q[along()] = along_coord;
    q[across] = across_coord;
    return q;
  }
};

// The axis across wall `side` (0: x, 1: y).
inline int AcrossAxis(int side) { return (side == kBottom || side == kTop) ? 1 : 0; }

inline WallFrame FrameOf(const Params& p, int side) {
  WallFrame f;
  f.across = AcrossAxis(side);
  const bool low = side == kBottom || side == kLeft;
  f.surface = low ? p.domain_min[f.across] : p.domain_max[f.across];
  f.inward = low ? 1.0 : -1.0;
  f.rightward = (side == kBottom || side == kRight) ? 1.0 : -1.0;
  return f;
}

}  // namespace droplab
