#pragma once
// Continuum surface force (Brackbill, Kothe & Zemach 1992) with CSPM-corrected normal and
// curvature, as in Qiang, Liu & Chen 2012 (METHOD.md section 2).
//   cbar_i = sum_j V_j c_j W_ij                      (self term included; walls take part)
//   n_i    = M_i^{-T} sum_j V_j (cbar_j - cbar_i) grad_i W_ij     points into the main phase
//   N_i    = |n_i| > 0.01 / h                        (Morris 2000: reliable normal)
//   kappa_i = -div(nhat)_i over pairs with N_i = N_j = 1, CSPM-corrected on that same set;
//            fluid pairs only unless Params::curvature_from_walls
//   a_s,i  = sigma kappa_i n_i / rho_avg             (fluid particles with N_i = 1 only)
// Sign check: a disc of the main phase has nhat pointing inwards and kappa = +1/R.
// Limits: the curvature is that of the level through each particle, so it varies by about the
// band width over R across the interface band; it is accurate where R >> 2h.
#include "kernel.h"
#include "neighbours.h"
#include "params.h"
#include "state.h"

namespace droplab {

void SmoothColour(const CubicSpline2D& kernel, const PairList& pairs, State& state);
// Fluid particles, and wall particles too where Params::curvature_from_walls (the others keep
// a zero, unreliable normal).
void ColourNormals(const Params& params, const PairList& pairs, State& state);
// Needs the unit normals after the contact-angle correction.
// The wall particles' turned normals all point the same way: they continue the interface into
// the wall straight, with no curvature. Summed in (METHOD.md), they make up about half of a
// first-layer particle's neighbours and pull its curvature towards 0, so the interface next to
// the wall holds less than its share of the capillary pressure and bulges out into a foot: the
// 120 degree drop's first fluid layer then spreads about one particle further at each end than
// its cap (README, "Where the method differs", has the measured effect). Left out,
// CSPM renormalises over the fluid neighbours, whose normals carry the curvature, and the
// contact angle still enters through the turned first layer and the wall colour.
void Curvature(const PairList& pairs, bool from_walls, State& state);
void SurfaceForce(const Params& params, State& state);

}  // namespace droplab
