#include "bessel.h"

#include <cmath>
#include <numbers>

namespace droplab {
namespace {

constexpr double kPi = std::numbers::pi;
// Below this |z| K comes from its integral, above from Hankel's series.
constexpr double kHankelFrom = 15.0;

// Hankel's series sum_k a_k z^-k and its derivative in z, to its smallest term.
void HankelSeries(int n, Complex z, Complex& sum, Complex& derivative) {
  const double mu = 4.0 * n * n;
  Complex term = 1.0, inv = 1.0 / z;
  sum = 1.0;
  derivative = 0.0;
  double last = 1.0;
  for (int k = 1; k < 200; ++k) {
    const double odd = 2.0 * k - 1.0;
    term *= (mu - odd * odd) / (8.0 * k) * inv;
    const double size = std::abs(term);
    if (size > last || size < 1e-18 * std::abs(sum)) break;
    last = size;
    sum += term;
    derivative -= static_cast<double>(k) * term * inv;
  }
}

}  // namespace

Complex ScaledBesselI(int n, Complex z) {
  const int points = 2 * static_cast<int>(std::ceil(std::abs(z))) + 64;
  Complex sum = 0.0;
  for (int j = 0; j < points; ++j) {
    const double u = 2 * kPi * j / points;
    sum += std::exp(z * (std::cos(u) - 1.0)) * std::cos(n * u);
  }
  return sum / static_cast<double>(points);
}

Complex ScaledBesselK(int n, Complex z) {
  if (std::abs(z) >= kHankelFrom) {
    Complex sum, derivative;
    HankelSeries(n, z, sum, derivative);
    return std::sqrt(kPi / (2.0 * z)) * sum;
  }
  // The trapezoid's error is about e^(-2 pi d / step), d = pi / 2 - |arg z| the half-width of the
  // strip where the integrand stays analytic and decaying.
  const double d = 0.5 * kPi - std::abs(std::arg(z));
  const double step = std::min(0.15, d / 7.0);
  const double end = std::acosh(1.0 + 45.0 / z.real());
  Complex sum = 0.5;  // the integrand at t = 0
  for (double t = step; t <= end; t += step)
    sum += std::exp(-z * (std::cosh(t) - 1.0)) * std::cosh(n * t);
  return step * sum;
}

Complex BesselILogDerivative(int n, Complex z) {
  return 0.5 * (ScaledBesselI(n - 1, z) + ScaledBesselI(n + 1, z)) / ScaledBesselI(n, z);
}

Complex BesselKLogDerivative(int n, Complex z) {
  if (std::abs(z) >= kHankelFrom) {
    Complex sum, derivative;
    HankelSeries(n, z, sum, derivative);
    return -1.0 - 0.5 / z + derivative / sum;
  }
  return -0.5 * (ScaledBesselK(n - 1, z) + ScaledBesselK(n + 1, z)) / ScaledBesselK(n, z);
}

}  // namespace droplab
