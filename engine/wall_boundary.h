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
#include "neighbours.h"
#include "params.h"
#include "state.h"

namespace droplab {

// The walls' pressure, density factor and velocity from the fluid's, at `time` (the body
// force's ramp).
void ExtrapolateWalls(const Params& params, const PairList& pairs, double time, Kinematics& kin);

}  // namespace droplab
