#pragma once
// The SPH kernels in 2D, both of support radius 2h (particles.kernel):
// - the cubic B-spline (Monaghan & Lattanzio 1985), the paper's:
//     W(q) = s (1 - 1.5 q^2 + 0.75 q^3)  for 0 <= q < 1
//          = s 0.25 (2 - q)^3            for 1 <= q < 2,   q = r / h,  s = 10 / (7 pi h^2)
// - Wendland's C2 (Wendland 1995; in 2D as Dehnen & Aly 2012 write it), whose Fourier transform
//   is positive, so that particles do not pair up under the pressure's pull:
//     W(q) = s (1 - q/2)^4 (2q + 1)      for 0 <= q < 2,                 s = 7 / (4 pi h^2)
//   with dW/dr / r = -5 s (1 - q/2)^3 / h^2, no division.
// The gradient with respect to x_i is grad_i W_ij = dW/dr * x_ij / r.
#include <cmath>
#include <numbers>

namespace droplab {

enum class KernelKind { kCubicSpline, kWendlandC2 };

// The spline's coefficients, named once: W below, and the smooth style's GLSL splat
// (render/smooth_style.cpp), which is written from them, so the picture and the paper's kernel
// are one.
inline constexpr double kSplineInnerQ2 = 1.5, kSplineInnerQ3 = 0.75, kSplineOuter = 0.25;

// The spline's W and dW/dr / r at r for 1 / h = inv_h and s = norm.
inline void KernelWAndGradFactor(double inv_h, double norm, double r, double& w, double& f) {
  const double q = r * inv_h;
  if (q < 1.0) {
    w = norm * (1.0 - kSplineInnerQ2 * q * q + kSplineInnerQ3 * q * q * q);
    f = norm * inv_h * inv_h * (-3.0 + 2.25 * q);
  } else if (q < 2.0) {
    const double t = 2.0 - q;
    w = norm * kSplineOuter * t * t * t;
    f = -norm * inv_h * 0.75 * t * t / r;
  } else {
    w = f = 0.0;
  }
}

// Wendland C2's W and dW/dr / r, in the order its vector paths repeat (kernel_factors.cpp).
inline void WendlandWAndGradFactor(double inv_h, double norm, double r, double& w, double& f) {
  const double q = r * inv_h;
  if (q < 2.0) {
    const double t = 1.0 - 0.5 * q;
    const double t3 = t * t * t;
    w = norm * (t3 * t) * (2.0 * q + 1.0);
    f = (-5.0 * norm * inv_h * inv_h) * t3;
  } else {
    w = f = 0.0;
  }
}

// The same for n squared distances (kernel_factors.cpp: one path per instruction set).
void KernelWAndGradFactors(double inv_h, double norm, int n, const double* r2, double* w,
                           double* f);
void WendlandWAndGradFactors(double inv_h, double norm, int n, const double* r2, double* w,
                             double* f);

class Kernel2D {
 public:
  explicit Kernel2D(double h, KernelKind kind = KernelKind::kCubicSpline)
      : h_(h),
        inv_h_(1.0 / h),
        norm_(kind == KernelKind::kWendlandC2 ? 7.0 / (4.0 * std::numbers::pi * h * h)
                                              : 10.0 / (7.0 * std::numbers::pi * h * h)),
        kind_(kind) {}

  double h() const { return h_; }
  double support() const { return 2.0 * h_; }
  KernelKind kind() const { return kind_; }

  double W(double r) const {
    const double q = r * inv_h_;
    if (kind_ == KernelKind::kWendlandC2) {
      double w, f;
      WendlandWAndGradFactor(inv_h_, norm_, r, w, f);
      return w;
    }
    if (q < 1.0) return norm_ * (1.0 - kSplineInnerQ2 * q * q + kSplineInnerQ3 * q * q * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return norm_ * kSplineOuter * t * t * t;
    }
    return 0.0;
  }

  // W(r) and dW/dr / r in one go, for r > 0 (the pair loop's hot path).
  void WAndGradFactor(double r, double& w, double& f) const {
    if (kind_ == KernelKind::kWendlandC2)
      WendlandWAndGradFactor(inv_h_, norm_, r, w, f);
    else
      KernelWAndGradFactor(inv_h_, norm_, r, w, f);
  }

  // WAndGradFactor for each of n distances 0 <= r < 2h+ given squared, r2[k], written to w[k]
  // and f[k] (w may be r2). Vectorised on the instruction set of ActiveSimdPath (simd.h): every
  // piece is evaluated for all lanes and one chosen, each by the same operations in the same
  // order as WAndGradFactor, so the values are the same to the bit on every path.
  void WAndGradFactors(int n, const double* r2, double* w, double* f) const {
    if (kind_ == KernelKind::kWendlandC2)
      WendlandWAndGradFactors(inv_h_, norm_, n, r2, w, f);
    else
      KernelWAndGradFactors(inv_h_, norm_, n, r2, w, f);
  }

  // dW/dr; negative inside the support, zero at r = 0 and beyond 2h.
  double dWdr(double r) const {
    const double q = r * inv_h_;
    if (kind_ == KernelKind::kWendlandC2) {
      if (q >= 2.0) return 0.0;
      const double t = 1.0 - 0.5 * q;
      return -5.0 * norm_ * inv_h_ * q * t * t * t;
    }
    if (q < 1.0) return norm_ * inv_h_ * (-3.0 * q + 2.25 * q * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return -norm_ * inv_h_ * 0.75 * t * t;
    }
    return 0.0;
  }

 private:
  double h_, inv_h_, norm_;
  KernelKind kind_;
};

}  // namespace droplab
