#pragma once
// Cubic B-spline kernel in 2D (Monaghan & Lattanzio 1985), support radius 2h.
//   W(q) = s (1 - 1.5 q^2 + 0.75 q^3)  for 0 <= q < 1
//        = s 0.25 (2 - q)^3            for 1 <= q < 2,   q = r / h,  s = 10 / (7 pi h^2)
// The gradient with respect to x_i is grad_i W_ij = dW/dr * x_ij / r.
#include <Eigen/Core>
#include <cmath>
#include <numbers>

namespace droplab {

class CubicSpline2D {
 public:
  explicit CubicSpline2D(double h)
      : h_(h), inv_h_(1.0 / h), norm_(10.0 / (7.0 * std::numbers::pi * h * h)) {}

  double h() const { return h_; }
  double support() const { return 2.0 * h_; }

  double W(double r) const {
    const double q = r * inv_h_;
    if (q < 1.0) return norm_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return norm_ * 0.25 * t * t * t;
    }
    return 0.0;
  }

  // W(r) and dW/dr / r in one go, for r > 0 (the pair loop's hot path).
  void WAndGradFactor(double r, double& w, double& f) const {
    const double q = r * inv_h_;
    if (q < 1.0) {
      w = norm_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
      f = norm_ * inv_h_ * inv_h_ * (-3.0 + 2.25 * q);
    } else if (q < 2.0) {
      const double t = 2.0 - q;
      w = norm_ * 0.25 * t * t * t;
      f = -norm_ * inv_h_ * 0.75 * t * t / r;
    } else {
      w = f = 0.0;
    }
  }

  // WAndGradFactor for each of n distances 0 <= r < 2h+ given squared, r2[k], written to w[k]
  // and f[k] (w may be r2). Four at a time as Eigen arrays, two to an instruction: every piece is
  // evaluated and one chosen, each by the same operations in the same order as WAndGradFactor,
  // so the values are the same to the bit.
  void WAndGradFactors(int n, const double* r2, double* w, double* f) const {
    using A = Eigen::Array4d;
    int k = 0;
    for (; k + 4 <= n; k += 4) {
      const A r = Eigen::Map<const A>(r2 + k).sqrt();
      const A q = r * inv_h_;
      const A t = 2.0 - q;
      const auto inner = q < 1.0;
      const auto inside = q < 2.0;
      const A f_k = inner.select(norm_ * inv_h_ * inv_h_ * (-3.0 + 2.25 * q),
                                 -norm_ * inv_h_ * 0.75 * t * t / r);
      const A w_k =
          inner.select(norm_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q), norm_ * 0.25 * t * t * t);
      Eigen::Map<A>(f + k) = inside.select(f_k, 0.0);
      Eigen::Map<A>(w + k) = inside.select(w_k, 0.0);
    }
    for (; k < n; ++k) WAndGradFactor(std::sqrt(r2[k]), w[k], f[k]);
  }

  // dW/dr; negative inside the support, zero at r = 0 and beyond 2h.
  double dWdr(double r) const {
    const double q = r * inv_h_;
    if (q < 1.0) return norm_ * inv_h_ * (-3.0 * q + 2.25 * q * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return -norm_ * inv_h_ * 0.75 * t * t;
    }
    return 0.0;
  }

 private:
  double h_, inv_h_, norm_;
};

}  // namespace droplab
