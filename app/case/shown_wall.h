#pragma once
// Which wall's angles the captions and the Parameters panel show: presentation, not physics,
// so it lives beside the parameter table rather than in engine/params.h.
#include "engine/params.h"

namespace droplab {

// The angle a caption or panel shows: the floor's where there is one, else the left wall's.
inline const WallSpec& ShownWall(const Params& p) {
  return p.walls[p.walls[kBottom].present ? kBottom : kLeft];
}
inline double ShownContactAngle(const Params& p) { return ShownWall(p).contact_angle_deg; }

// Whether the walls that exist differ in their static angle or window: the Parameters panel
// then gives each wall its own sliders instead of one for all.
inline bool WallsDiffer(const Params& p) {
  const WallSpec* first = nullptr;
  for (const WallSpec& w : p.walls) {
    if (!w.present) continue;
    if (first && (w.contact_angle_deg != first->contact_angle_deg ||
                  w.advancing() != first->advancing() || w.receding() != first->receding()))
      return true;
    if (!first) first = &w;
  }
  return false;
}

}  // namespace droplab
