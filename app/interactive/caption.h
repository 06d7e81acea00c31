#pragma once
// What the frame's caption says of the walls, from the parameters the engine has now: one
// angle (and window) when every wall has the same, else each wall's.
#include <limits>

#include "app/case/shown_wall.h"
#include "engine/params.h"
#include "render/view.h"

namespace droplab {

inline void SetCaption(View& v, const Params& p) {
  v.contact_angle_deg = ShownContactAngle(p);
  v.receding_deg = ShownWall(p).receding();
  v.advancing_deg = ShownWall(p).advancing();
  v.walls_differ = WallsDiffer(p);
  for (int side = 0; side < 4; ++side) {
    const WallSpec& w = p.walls[side];
    const double none = std::numeric_limits<double>::quiet_NaN();
    v.wall_angle_deg[side] = w.present ? w.contact_angle_deg : none;
    v.wall_receding_deg[side] = w.present ? w.receding() : none;
    v.wall_advancing_deg[side] = w.present ? w.advancing() : none;
  }
}

}  // namespace droplab
