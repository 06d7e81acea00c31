#pragma once
// A circle through interface points: the drop diagnostics' angles and the hysteresis model's
// contact-line angles are read off it.
#include <vector>

#include "vec.h"

namespace droplab {

struct Circle {
  Vec2 centre;
  double radius;
};
// Algebraic least-squares circle (Kasa 1976); radius NaN for fewer than three points.
Circle FitCircle(const std::vector<Vec2>& points);

}  // namespace droplab
