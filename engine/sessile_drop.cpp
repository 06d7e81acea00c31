#include "sessile_drop.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

namespace droplab {
namespace {

struct Profile {
  double x = 0, zeta = 0, area = 0;
  bool valid = true;
};

// d(x, zeta, area) / du along phi = phi(u), dphi / du = phi'(u), for the half-width x.
void Rates(double kappa0, double b, double phi, double dphi, double x, double out[3]) {
  // 2 (1 - cos phi) as 4 sin^2(phi / 2): near a flat apex phi is far below the rounding of cos.
  const double half = std::sin(phi / 2), k2 = kappa0 * kappa0 + 4 * b * half * half;
  const double k = k2 > 0 ? std::sqrt(k2) : std::numeric_limits<double>::quiet_NaN();
  out[0] = std::cos(phi) / k * dphi;
  out[1] = std::sin(phi) / k * dphi;
  out[2] = 2 * x * out[1];
}

// Classical RK4 over u in [0, u_end] with phi = phi_of(u), adding to p.
template <class PhiOf>
void Integrate(double kappa0, double b, double u_end, PhiOf phi_of, Profile& p) {
  constexpr int kSteps = 400;
  const double du = u_end / kSteps;
  for (int s = 0; s < kSteps; ++s) {
    const double u = s * du;
    double k1[3], k2[3], k3[3], k4[3];
    const auto at = [&](double uu, double x, double out[3]) {
      const auto [phi, dphi] = phi_of(uu);
      Rates(kappa0, b, phi, dphi, x, out);
    };
    at(u, p.x, k1);
    at(u + du / 2, p.x + du / 2 * k1[0], k2);
    at(u + du / 2, p.x + du / 2 * k2[0], k3);
    at(u + du, p.x + du * k3[0], k4);
    p.x += du / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]);
    p.zeta += du / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1]);
    p.area += du / 6 * (k1[2] + 2 * k2[2] + 2 * k3[2] + k4[2]);
  }
}

// Near a flat apex kappa ~ sqrt(kappa_0^2 + b phi^2), so for b > 0 the first part, phi up to
// kFlat, goes in v with phi = c sinh(v), c = kappa_0 / sqrt(b): dphi / kappa = dv / sqrt(b) is
// then uniform however long the flat top is (a puddle's). The rest, where kappa is at least
// sqrt(2 b (1 - cos kFlat)), goes in phi. 2 x 400 steps put the error below 1e-9 of the size.
Profile Shape(double kappa0, double theta, double b) {
  constexpr double kFlat = 0.3;
  Profile p;
  double phi1 = 0;
  if (b > 0) {
    phi1 = std::min(theta, kFlat);
    const double c = kappa0 / std::sqrt(b);
    Integrate(
        kappa0, b, std::asinh(phi1 / c),
        [c](double v) {
          return std::pair{c * std::sinh(v), c * std::cosh(v)};
        },
        p);
  }
  if (theta > phi1)
    Integrate(
        kappa0, b, theta - phi1,
        [phi1](double u) {
          return std::pair{phi1 + u, 1.0};
        },
        p);
  const double half = std::sin(theta / 2), end2 = kappa0 * kappa0 + 4 * b * half * half;
  p.valid = std::isfinite(p.area) && end2 > 0;
  return p;
}

}  // namespace

SessileDrop SessileDropShape(double area, double theta, double b) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!(area > 0) || !(theta > 0) || !(theta < std::numbers::pi)) return {nan, nan, nan};
  // The cap of the same area brackets the apex curvature from above for b > 0 (the pressed drop
  // is flatter on top) and from below for b < 0.
  const double cap = std::sqrt((theta - std::sin(theta) * std::cos(theta)) / area);
  double lo = b >= 0 ? cap * 1e-300 : cap, hi = b >= 0 ? cap : cap * 1e8;
  if (b == 0) lo = hi = cap;
  for (int it = 0; it < 200 && hi - lo > 1e-14 * hi; ++it) {
    const double mid = std::sqrt(lo * hi);
    const Profile p = Shape(mid, theta, b);
    // Too small an apex curvature hangs a drop that has no shape (b < 0): curve it more.
    if (!p.valid || p.area > area)
      lo = mid;
    else
      hi = mid;
  }
  const double kappa0 = std::sqrt(lo * hi);
  const Profile p = Shape(kappa0, theta, b);
  if (!p.valid || std::abs(p.area - area) > 1e-6 * area) return {nan, nan, nan};
  return {2 * p.x, p.zeta, kappa0};
}

}  // namespace droplab
