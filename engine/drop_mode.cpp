#include "drop_mode.h"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "bessel.h"

namespace droplab {
namespace {

constexpr double kPi = std::numbers::pi;
using Mat4c = Eigen::Matrix<Complex, 4, 4>;
using Vec4c = Eigen::Matrix<Complex, 4, 1>;

// The problem in units of R, 1 / omega_0 and rho_1 + rho_2.
struct Scaled {
  int n;
  double rho_in, rho_out, mu_in, mu_out, sigma, omega0;
};

Scaled Scale(const DropFluids& f) {
  const double rho = f.rho_in + f.rho_out, R = f.radius;
  const double w0 = std::sqrt(InviscidOmega2(f));
  return {f.n,
          f.rho_in / rho,
          f.rho_out / rho,
          f.mu_in / (rho * R * R * w0),
          f.mu_out / (rho * R * R * w0),
          f.sigma / (rho * R * R * R * w0 * w0),
          w0};
}

// The interface conditions on (A, B, C, D), the amplitudes of r^n, I_n(k_1 r) / I_n(k_1),
// r^-n, K_n(k_2 r) / K_n(k_2), at r = 1, for the growth rate s, with the kinematic condition
// H = n f_1(1) / s put into the normal-stress row. A start from H_0 = 1 at rest adds H_0 / s to
// H, which the right-hand side S (n^2 - 1) / s of that row carries (ShapeTransform).
Mat4c Conditions(const Scaled& p, Complex s) {
  const int n = p.n;
  const double n2 = n * n;
  const Complex k1 = std::sqrt(s * p.rho_in / p.mu_in), k2 = std::sqrt(s * p.rho_out / p.mu_out);
  const Complex dI = k1 * BesselILogDerivative(n, k1), dK = k2 * BesselKLogDerivative(n, k2);
  // f(1), f'(1), f''(1) of each column.
  const Complex f[4][3] = {{1.0, double(n), n * (n - 1.0)},
                           {1.0, dI, k1 * k1 + n2 - dI},
                           {1.0, -double(n), n * (n + 1.0)},
                           {1.0, dK, k2 * k2 + n2 - dK}};
  Mat4c M;
  for (int c = 0; c < 4; ++c) {
    const bool inside = c < 2;
    const double sign = inside ? 1.0 : -1.0, mu = inside ? p.mu_in : p.mu_out;
    const Complex &v = f[c][0], &d = f[c][1], &dd = f[c][2];
    M(0, c) = sign * v;                       // u_r
    M(1, c) = sign * d;                       // u_theta
    M(2, c) = sign * mu * (dd - d + n2 * v);  // tangential stress
    const Complex tau = 2.0 * mu * double(n) * (d - v);
    // Pressure of the potential parts, p = -rho s phi: -rho_1 s A inside, rho_2 s C outside.
    const Complex pressure = c == 0 ? -p.rho_in * s : (c == 2 ? p.rho_out * s : Complex(0.0));
    // Normal stress, outside minus inside, less the tension's sigma (n^2 - 1) H.
    M(3, c) = inside ? -(tau - pressure) - p.sigma * (n2 - 1) * double(n) * v / s : tau - pressure;
  }
  return M;
}

// H^(s) of a start from H = 1 at rest.
Complex ShapeTransform(const Scaled& p, Complex s) {
  Vec4c rhs = Vec4c::Zero();
  rhs(3) = p.sigma * (p.n * p.n - 1.0) / s;
  const Vec4c x = Conditions(p, s).partialPivLu().solve(rhs);
  return (1.0 + double(p.n) * (x(0) + x(1))) / s;
}

}  // namespace

double InviscidOmega2(const DropFluids& f) {
  const double R = f.radius;
  return f.n * (f.n * f.n - 1.0) * f.sigma / ((f.rho_in + f.rho_out) * R * R * R);
}

double PotentialFlowDecay(const DropFluids& f) {
  return 2.0 * f.n * ((f.n - 1) * f.mu_in + (f.n + 1) * f.mu_out) /
         ((f.rho_in + f.rho_out) * f.radius * f.radius);
}

std::complex<double> NormalMode(const DropFluids& f) {
  const Scaled p = Scale(f);
  const double g = std::min(PotentialFlowDecay(f) / p.omega0, 0.9);
  const auto det = [&](Complex s) { return Conditions(p, s).determinant(); };
  // The secant method from the potential flow's root.
  Complex a(-g, std::sqrt(1 - g * g)), b = a * 1.01;
  Complex fa = det(a), fb = det(b);
  for (int it = 0; it < 100 && std::abs(b - a) > 1e-14 * std::abs(b); ++it) {
    const Complex c = b - fb * (b - a) / (fb - fa);
    a = b;
    fa = fb;
    b = c;
    fb = det(b);
  }
  return b * p.omega0;
}

double ShapeFromRest(const DropFluids& f, double t) {
  const Scaled p = Scale(f);
  const double tau = t * p.omega0;
  constexpr int kNodes = 24;
  const double r = 2.0 * kNodes / (5.0 * tau);
  double sum = 0.5 * std::real(ShapeTransform(p, r)) * std::exp(r * tau);
  for (int k = 1; k < kNodes; ++k) {
    const double th = k * kPi / kNodes, cot = 1.0 / std::tan(th);
    const Complex s(r * th * cot, r * th);
    const double sig = th + (th * cot - 1.0) * cot;
    sum += std::real(std::exp(tau * s) * ShapeTransform(p, s) * Complex(1.0, sig));
  }
  return r / kNodes * sum;
}

double PeriodicBoxPeriodFactor(const DropFluids& f, double L) {
  const int n = f.n, m = 2 * n;
  // The lattice sum over |p|, |q| <= 50; what it leaves out is below 1e-4 of G_4 (the rings
  // beyond cancel by their fourfold symmetry), 1e-7 of the period.
  Complex G = 0.0;
  for (int a = -50; a <= 50; ++a)
    for (int c = -50; c <= 50; ++c)
      if (a != 0 || c != 0) G += 1.0 / std::pow(Complex(a, c), m);
  double binom = 1;
  for (int k = 1; k <= n; ++k) binom = binom * (m - 1 - n + k) / k;
  const double b = binom * G.real() * std::pow(f.radius / L, m);
  const double inertia = (1 + b) / (1 - b);
  return std::sqrt((f.rho_in + f.rho_out * inertia) / (f.rho_in + f.rho_out));
}

}  // namespace droplab
