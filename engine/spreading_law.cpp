#include "spreading_law.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace droplab {

double CapAngle(double area, double contact_length) {
  // At fixed base the cap's area grows with its angle from 0 to infinity: bisection.
  const double quarter = 0.25 * contact_length * contact_length;
  double lo = 0, hi = std::numbers::pi;
  for (int k = 0; k < 200 && hi - lo > 1e-15; ++k) {
    const double mid = 0.5 * (lo + hi), s = std::sin(mid);
    const double cap = quarter * (mid - s * std::cos(mid)) / (s * s);
    (cap < area ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

std::vector<double> SpreadingByLineFriction(double area, double sigma, double theta_s, double zeta,
                                            double t0, double l0,
                                            const std::vector<double>& times) {
  const double cos_s = std::cos(theta_s);
  const auto rate = [&](double l) {
    return 2 * sigma * (cos_s - std::cos(CapAngle(area, l))) / zeta;
  };
  std::vector<double> out;
  double t = t0, l = l0;
  for (double target : times) {
    while (t < target) {
      // A step a thousandth of the time the law takes to move L by itself, and a hundredth of
      // its relaxation time 1 / |d rate / dL| near the end: the integration's own error stays
      // far below what it is compared with.
      const double r = rate(l), dl = 1e-6 * l;
      const double relax = dl / std::max(std::abs(rate(l + dl) - r), 1e-300);
      const double h =
          std::min({target - t, 1e-3 * l / std::max(std::abs(r), 1e-300), 0.01 * relax});
      const double k1 = r, k2 = rate(l + 0.5 * h * k1), k3 = rate(l + 0.5 * h * k2),
                   k4 = rate(l + h * k3);
      l += h * (k1 + 2 * k2 + 2 * k3 + k4) / 6;
      t = h == target - t ? target : t + h;
    }
    out.push_back(l);
  }
  return out;
}

double DeviationFromSpreadingLaw(double area, double sigma, double theta_s, double zeta,
                                 const std::vector<double>& t, const std::vector<double>& length,
                                 const std::vector<double>& angle_left,
                                 const std::vector<double>& angle_right) {
  constexpr double kCapBelowDeg = 150;
  size_t start = 0;
  while (start < t.size() && !(angle_left[start] < kCapBelowDeg &&
                               angle_right[start] < kCapBelowDeg && length[start] > 0))
    ++start;
  if (start == t.size()) return std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> times(t.begin() + start, t.end());
  const std::vector<double> law =
      SpreadingByLineFriction(area, sigma, theta_s, zeta, t[start], length[start], times);
  double worst = 0;
  for (size_t k = 0; k < law.size(); ++k) {
    const double d = std::abs(length[start + k] / law[k] - 1);
    if (std::isfinite(d)) worst = std::max(worst, d);
  }
  return worst;
}

}  // namespace droplab
