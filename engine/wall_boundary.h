#pragma once
// Wall boundary condition of Adami, Hu & Adams 2012 (J. Comput. Phys. 231, 7057) for the dummy
// wall particles:
//   P_w = ( sum_f P_f W_wf + sum_f rho_f (g_f - a_w) . x_wf W_wf ) / sum_f W_wf
// with g_f the body force the fluid particle feels (momentum.h: g, or its buoyancy share).
//   v_w = 2 v_wall - sum_f v_f W_wf / sum_f W_wf            (no slip; walls are still here)
// and the wall density from the inverse equation of state. With two phases the wall density
// depends on which fluid looks at it, so the wall stores the factor (1 + P_w / B)^(1/7) and a
// fluid particle of rest density rho0 sees the wall at density rho0 times that factor.
// A wall particle with no fluid in its support gets zero pressure and velocity.
//
// The dummy particles' pressure is all that keeps fluid out of a wall, and fluid in tension
// beside it (the drops run with no background pressure) gives the wall a negative pressure that
// pulls: a particle can be drawn through the fluid's first layer into the gap between two wall
// particles. Params::impermeable_walls makes the wall's surface (the domain's edge, half a
// spacing from the first wall layer's centres and from the first fluid layer's) a hard limit: a
// particle whose centre crosses it is put back on it and its velocity into the wall is taken
// off, a perfectly inelastic collision. It does nothing to a particle on the fluid's side, so a
// run in which none crosses writes the same bytes with it or without it.
#include <algorithm>

#include "neighbours.h"
#include "params.h"
#include "state.h"
#include "vec.h"

namespace droplab {

// The walls' pressure, density factor and velocity from the fluid's, at `time` (the body
// force's ramp).
void ExtrapolateWalls(const Params& params, const PairList& pairs, double time, Kinematics& kin);

// With Params::impermeable_walls, a fluid particle at x moving at v that has crossed a wall's
// surface is put back on it and keeps only its velocity along it and away from it.
inline void KeepOutOfWalls(const Params& p, Vec2& x, Vec2& v) {
  for (int axis = 0; axis < 2; ++axis) {
    const bool low = p.walls[axis == 0 ? kLeft : kBottom].present;
    const bool high = p.walls[axis == 0 ? kRight : kTop].present;
    if (low && x[axis] < p.domain_min[axis]) {
      x[axis] = p.domain_min[axis];
      v[axis] = std::max(v[axis], 0.0);
    } else if (high && x[axis] > p.domain_max[axis]) {
      x[axis] = p.domain_max[axis];
      v[axis] = std::min(v[axis], 0.0);
    }
  }
}

}  // namespace droplab
