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
//
// The surface stress (Params::surface_force = kStress; Hu & Adams, J. Comput. Phys. 213, 2006):
//   Pi_i  = sigma (|n_i| I / 2 - n_i n_i^T / |n_i|)      traceless, n_i the CSPM grad cbar above
//   a_s,i = sum_j V_j (Pi_i + Pi_j) grad_i W_ij / rho_i   every particle, no reliability filter
// In the continuum div(sigma |grad C| (I - nhat nhat)) = sigma kappa grad C exactly (kappa =
// -div nhat), and the traceless Pi differs from that by sigma grad|grad C| / 2, a gradient the
// pressure takes up. The pairs are antisymmetric, so momentum is kept to round-off; no curvature
// is taken. Wall particles enter the sum with the gradient of the colour the wall colour rule
// gives them (the interface continued into the wall at the contact angle) and with the turned
// normals of the contact-line particles (wall_adhesion.h). The artificial stress of momentum.h
// is the only control of particle pairing (README, "Convergence", has where that falls short).
#include <vector>

#include "kernel.h"
#include "neighbours.h"
#include "params.h"
#include "state.h"

namespace droplab {

// Each stage reads the groups it takes as const and writes the ones it takes as not (state.h).
// cbar from colour.
void SmoothColour(const Kernel2D& kernel, const PairList& pairs, const Kinematics& kin,
                  InterfaceFields& itf);
// Fluid particles, and wall particles too where Params::curvature_from_walls (the others keep
// a zero, unreliable normal).
// normal, unit_normal and reliable from cbar.
void ColourNormals(const Params& params, const PairList& pairs, const Kinematics& kin,
                   InterfaceFields& itf);
// Needs the unit normals after the contact-angle correction.
// The wall particles' turned normals all point the same way: they continue the interface into
// the wall straight, with no curvature. Summed in (METHOD.md), they make up about half of a
// first-layer particle's neighbours and pull its curvature towards 0, so the interface next to
// the wall holds less than its share of the capillary pressure and bulges out into a foot: the
// 120 degree drop's first fluid layer then spreads about one particle further at each end than
// its cap (README, "Where the method differs", has the measured effect). Left out,
// CSPM renormalises over the fluid neighbours, whose normals carry the curvature, and the
// contact angle still enters through the turned first layer and the wall colour.
// curvature from unit_normal and reliable.
void Curvature(const PairList& pairs, bool from_walls, const Kinematics& kin, InterfaceFields& itf);
// accel_surface: sigma kappa n / rho_mean (CSF).
void SurfaceForce(const Params& params, const Kinematics& kin, const InterfaceFields& itf,
                  Forces& out);
// The divergence of the surface stress above into accel_surface; `stress` is scratch. Needs the
// normals of the wall particles too (ColourNormals computes them for this force).
void SurfaceStressForce(const Params& params, const PairList& pairs, const Kinematics& kin,
                        const InterfaceFields& itf, Forces& out, std::vector<Mat2>& stress);

}  // namespace droplab
