#pragma once
// Equation of state, continuity and momentum for the fluid particles (METHOD.md section 1).
//   P = B ((rho / rho0)^7 - 1) + P_b, one B for every phase
// P_b (Params::background_pressure, 0 unless the case sets it) leaves the pressure gradient of the
// continuum alone; in the sum below it becomes a repulsion between disordered particles. The
// tank needs it: its capillary pressure (17 Pa) is below the acoustic noise (about +-50 Pa), the
// pressure is negative in places, pairs there attract, and water particles work their way up
// the walls through the oil until the level reaches the lid.
//   d rho_i / dt = m_i sum_j v_ij . grad_i W_ij                   (Ott & Schnetter 2003)
//   dv_i / dt = - sum_j m_j ((P_i + P_j) / (rho_i rho_j) + f_ij^4 R_ij) grad_i W_ij
//               + sum_j m_j (mu_i + mu_j) / (rho_i rho_j) (x_ij . grad_i W_ij) / (r^2 + eta^2) v_ij
//               + a_s,i + g_i - damping v_i
// The body force g_i = g (1 - rho_ref / rho_0,i) (Params::BodyAcceleration). In the full form
// rho_ref = 0: every particle feels g, and the pressure carries the whole hydrostatic field,
// rho g H across the box (10 kPa in the wetting box at a Bond number of 0.5), so that a case
// without a large background pressure goes into tension at one end, where the particles clump
// and leave the walls. In the buoyancy form rho_ref is the surrounding phase's density and the
// pressure is p - rho_ref g . x, which changes nothing in the continuum where fluid fills the box
// (the gradient of rho_ref g . x is rho_ref g, taken out of both sides): the surrounding phase
// feels no body force, the drop its buoyancy, and the pressure keeps only what differs from the
// surrounding phase's hydrostatics (a Bond number times sigma / R across the drop).
// The viscous term is Morris, Fox & Zhu 1997 with eta^2 = 0.01 h^2; the artificial stress is
// Monaghan 2000 with f_ij = W_ij / W(dx), R_i = eps |P_i - P_b| / rho_i^2 for either sign of
// pressure (eps = Params::artificial_stress, 0.2). The background pressure is left out of it: it
// is there to make the pressure term repel (above), and as eps P_b / rho^2 it would add a
// stiffness of its own that holds contact lines back (README, Where the method differs).
// On a lattice a smooth field R gives sum_j m_j f_ij^4 (R_i + R_j) grad_i W_ij = beta grad R,
// beta = sum_j f^4 x_ij . grad W / sum_j x_ij . grad W (0.293 at h = 1.5 dx): the artificial
// stress then carries eps beta of every pressure gradient, so a drop holds its Laplace jump with
// an EOS pressure that much low. Params::artificial_stress_gradient_free weighs the pairs by
// f^4 - beta instead, beta summed over the initial square lattice: the pair force is still
// antisymmetric (momentum is kept) and still repels a pair closer than dx (f > 1), a smooth
// pressure field no longer feels it, and at the nearest-neighbour distance, where W'' = 0 for
// h = 1.5 dx, the -beta part adds no stiffness.
// Wall neighbours enter with the extrapolated pressure and no-slip velocity of wall_boundary.h,
// their volume dx^2, and their real (zero) velocity in the continuity equation.
// Density is advanced like position, with the half-step velocities (see solver.h): kicking it
// together with velocity would integrate the acoustic pair (v, rho) by forward Euler, which
// grows without bound.
#include <vector>

#include "kernel.h"
#include "neighbours.h"
#include "params.h"
#include "state.h"

namespace droplab {

// d rho / dt from the current positions and the velocities the particles move with, `vel`
// (the state's own, or the transport velocity of transport_velocity.h); walls enter with zero
// velocity.
void Continuity(const PairList& pairs, const std::vector<Vec2>& vel, Kinematics& kin);
// pressure and volume from rho.
void EquationOfState(const Params& params, Kinematics& kin);
// beta above, for the kernel and the lattice spacing dx.
double ArtificialStressGradientShare(const Kernel2D& kernel, double dx);
// What particle j brings to the momentum sum of a fluid particle of phase q: for a wall, the
// density and mass of q's rest density and q's viscosity. Worked out once per particle and phase,
// not once per pair.
struct MomentumSide {
  double rho, mass, stress, viscosity;  // stress: R_j
};

// accel from the kinematics and accel_surface, at `time` (the body force's ramp). `damping` is
// the drag rate in force now (0 when off); `beta` the share subtracted from f^4
// (ArtificialStressGradientShare, or 0 for the paper's form); `sides` is scratch.
void Momentum(const Params& params, const Kernel2D& kernel, const PairList& pairs, double damping,
              double beta, double time, const Kinematics& kin, Forces& out,
              std::vector<MomentumSide>& sides);

}  // namespace droplab
