#pragma once
// Logarithmic derivatives of the modified Bessel functions I_n and K_n of complex argument, for
// the viscous drop mode (drop_mode.h), which needs only these ratios: its columns are normalised
// by I_n(k R) and K_n(k R), so no value that overflows is ever formed.
//   I_n(z) e^-z = (1 / pi) int_0^pi e^(z (cos u - 1)) cos(n u) du     (integer n, any z)
//   K_n(z) e^z  = int_0^inf e^(-z (cosh t - 1)) cosh(n t) dt          (Re z > 0)
// Both integrands are smooth and periodic (I) or even and decaying double-exponentially (K), so
// the trapezoidal rule converges geometrically. For |z| >= 15 K uses Hankel's asymptotic series
// instead, K_n(z) ~ sqrt(pi / 2z) e^-z sum_k a_k(n) / z^k, summed to its smallest term (its
// error is then about e^(-2|z|)). Abramowitz & Stegun 9.6.19, 9.6.24 and 9.7.2.
#include <complex>

namespace droplab {

using Complex = std::complex<double>;

// I_n'(z) / I_n(z), n >= 1.
Complex BesselILogDerivative(int n, Complex z);
// K_n'(z) / K_n(z), n >= 1, Re z > 0.
Complex BesselKLogDerivative(int n, Complex z);
// I_n(z) e^-z and K_n(z) e^z, for the tests (Wronskian I_n K_n' - I_n' K_n = -1 / z).
Complex ScaledBesselI(int n, Complex z);
Complex ScaledBesselK(int n, Complex z);

}  // namespace droplab
