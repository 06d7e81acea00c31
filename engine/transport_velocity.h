#pragma once
// A transport velocity (Adami, Hu & Adams, J. Comput. Phys. 241, 2013), Params::transport_pressure
// p_t > 0: the particles drift with
//   u~_i = u_i + (dt / 2) a_t,i,   a_t,i = -(p_t / m_i) sum_j (V_i^2 + V_j^2) grad_i W_ij,
// the push a uniform background pressure p_t would give (wall particles take part with their
// volume dx^2). On a uniform lattice with a full support it vanishes; on a disordered one it
// moves particles from where they crowd to where they are sparse, against the pairing and the
// clumping of a fluid in tension. The momentum equation keeps no background pressure
// (momentum.h), so the fluid is not held in compression, which holds contact lines back; the
// density follows the drift (continuity with u~, so that it stays the particles' own), and the
// pair term rho u (u~ - u) of Adami's momentum equation is left out: (dt / 2) a_t is a small
// fraction of a spacing per step, and the drift carries no momentum of its own.
#include <vector>

#include "neighbours.h"
#include "state.h"
#include "vec.h"

namespace droplab {

// a_t of every fluid particle into `a` (resized to n_fluid), from the pairs and volumes of the
// last evaluation at the current positions.
void TransportAcceleration(const PairList& pairs, double transport_pressure, const Kinematics& kin,
                           std::vector<Vec2>& a);

}  // namespace droplab
