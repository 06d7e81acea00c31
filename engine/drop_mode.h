#pragma once
// The shape modes of a viscous 2D drop in another viscous fluid, linear theory (README,
// "Convergence", derives it): a drop of radius R, density and viscosity rho_1, mu_1 in a fluid of
// rho_2, mu_2, tension sigma, its interface r = R + H(t) cos(n theta). The streamfunction
// f(r) sin(n theta) e^(st) of each fluid is a potential part (r^n inside, r^-n outside) and a
// vortical part (I_n(k_1 r) inside, K_n(k_2 r) outside, k^2 = s rho / mu); the velocity (both
// components) and the tangential stress are continuous at r = R, the normal stress jumps by
// sigma (n^2 - 1) H / R^2, and dH/dt = u_r(R). The four conditions on the four amplitudes:
// - no start: a normal mode where their determinant vanishes (s = -gamma + i omega; the least
//   damped one is found from Lamb's inviscid omega_0 and the potential-flow gamma of
//   README "Convergence");
// - a start at rest from H(0) = H_0: the Laplace transform H^(s), inverted on Talbot's contour
//   (the fixed Talbot method of Abate & Valko 2004, 24 nodes, about 1e-9 relative).
// Unlike the potential flow, both carry the vorticity layer at the interface, sqrt(2 nu / omega)
// thick (16 um for the paper's drop, a quarter of R), which lengthens that drop's period by 9 %;
// the potential-flow estimate leaves it out.
#include <complex>

namespace droplab {

struct DropFluids {
  double radius = 0;               // R, m
  double rho_in = 0, mu_in = 0;    // the drop: kg/m^3, Pa s
  double rho_out = 0, mu_out = 0;  // around it
  double sigma = 0;                // N/m
  int n = 2;                       // the mode, n >= 2
};

// Lamb's inviscid omega_0^2 = n (n^2 - 1) sigma / ((rho_1 + rho_2) R^3), 1/s^2.
double InviscidOmega2(const DropFluids& f);
// The potential flow's amplitude decay rate 2 n ((n - 1) mu_1 + (n + 1) mu_2) / ((rho_1 + rho_2)
// R^2), 1/s.
double PotentialFlowDecay(const DropFluids& f);
// The least damped normal mode s = -gamma + i omega, 1/s.
std::complex<double> NormalMode(const DropFluids& f);
// H(t) / H_0 for a drop started at rest with H(0) = H_0; t > 0, s.
double ShapeFromRest(const DropFluids& f, double t);

// The share of a periodic square box of side L in the period, inviscid: the periodic images of
// the outer flow's multipole B r^-n cos(n theta) add B b R^-2n r^n cos(n theta) about the drop,
// b = C(2n - 1, n) G_2n (R / L)^2n with the square lattice's sum G_2n = sum' (p + i q)^-2n over
// (p, q) != 0 (G_4 = 3.1512); so the outer potential is B (r^-n + b R^-2n r^n), and at r = R
// its inertia (phi / phi_r) grows by (1 + b) / (1 - b), as for a circular wall of radius
// R b^(-1/2n). Returns T_box / T_free = sqrt((rho_1 + rho_2 (1 + b) / (1 - b)) / (rho_1 + rho_2)).
double PeriodicBoxPeriodFactor(const DropFluids& f, double box_side);

}  // namespace droplab
