// Both kernels (engine/kernel.h): normalised, their lattice sums, dW/dr, and the same bits on
// every instruction set.
#include "engine/kernel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "engine/simd.h"
#include "engine/vec.h"

namespace droplab {
namespace {

constexpr double kDx = 1.0;

// Sum over the lattice points around the origin (the origin itself included).
template <class F>
void ForLattice(double h, F&& f) {
  const int reach = static_cast<int>(std::ceil(2 * h / kDx)) + 1;
  for (int j = -reach; j <= reach; ++j)
    for (int i = -reach; i <= reach; ++i) f(Eigen::Vector2d(i * kDx, j * kDx));
}

class Kernels : public ::testing::TestWithParam<KernelKind> {};

TEST_P(Kernels, IntegratesToOne) {
  // Midpoint quadrature on a fine grid: the error is O(step^2).
  const Kernel2D k(1.0, GetParam());
  const double step = 0.01;
  double sum = 0;
  for (double y = -2 + step / 2; y < 2; y += step)
    for (double x = -2 + step / 2; x < 2; x += step) sum += k.W(std::hypot(x, y)) * step * step;
  EXPECT_NEAR(sum, 1.0, 1e-4);
}

TEST_P(Kernels, LatticeSumsAreUnityAndIdentity) {
  // At h = 1.5 dx, sum V W = 1 and sum V (x_j - x_i) (grad W)^T = I within about 1 % on a lattice
  // (neither kernel is exactly normalised on a discrete lattice).
  const Kernel2D k(1.5 * kDx, GetParam());
  double sum_w = 0;
  Eigen::Matrix2d m = Eigen::Matrix2d::Zero();
  ForLattice(k.h(), [&](const Eigen::Vector2d& xj) {
    const double r = xj.norm();
    sum_w += kDx * kDx * k.W(r);
    if (r > 0) {
      const Eigen::Vector2d xij = -xj;  // x_i - x_j with x_i at the origin
      const Eigen::Vector2d grad = xij * (k.dWdr(r) / r);
      m -= kDx * kDx * xij * grad.transpose();
    }
  });
  EXPECT_NEAR(sum_w, 1.0, 0.01);
  EXPECT_NEAR(m(0, 0), 1.0, 0.01);
  EXPECT_NEAR(m(1, 1), 1.0, 0.01);
  EXPECT_NEAR(m(0, 1), 0.0, 1e-12);
}

TEST_P(Kernels, DerivativeMatchesFiniteDifference) {
  const Kernel2D k(0.7, GetParam());
  for (double r = 0.05; r < 1.4; r += 0.05) {
    const double e = 1e-6;
    const double fd = (k.W(r + e) - k.W(r - e)) / (2 * e);
    EXPECT_NEAR(k.dWdr(r), fd, 1e-6 * std::abs(k.W(0))) << "r = " << r;
  }
  for (double r = 0.01; r < 1.5; r += 0.01) {
    double w, f;
    k.WAndGradFactor(r, w, f);
    EXPECT_DOUBLE_EQ(w, k.W(r));
    EXPECT_NEAR(f * r, k.dWdr(r), 1e-12 * std::abs(k.dWdr(0.5)));
  }
  EXPECT_EQ(k.W(1.4), 0.0);
  EXPECT_EQ(k.dWdr(1.4), 0.0);
}

TEST_P(Kernels, EveryInstructionSetGivesTheSameBits) {
  // The pair loop evaluates the kernel several pairs at a time (WAndGradFactors), on the widest
  // instruction set the CPU has (simd.h); the results must be those of WAndGradFactor exactly,
  // or runs would change with the number of candidates per particle and from machine to machine.
  const Kernel2D k(0.7, GetParam());
  std::vector<double> r2;
  for (double r = 0; r < 1.4; r += 0.0137) r2.push_back(r * r);
  // The edges: r = h and r = 2h, and squared distances whose root rounds to 2h.
  for (double r : {0.7, std::nextafter(0.7, 0.0), std::nextafter(0.7, 1.0), 1.4})
    r2.push_back(r * r);
  r2.push_back(std::nextafter(1.4 * 1.4, 0.0));
  r2.push_back(1.4 * 1.4 * (1 - 1e-16));
  r2.push_back(0.3);
  r2.push_back(1e-300);
  const SimdPath was = ActiveSimdPath();
  std::vector<SimdPath> paths = {SimdPath::kBaseline};
  if (CpuHasAvx2()) paths.push_back(SimdPath::kAvx2);
  for (SimdPath path : paths) {
    ASSERT_EQ(SetSimdPath(path), path);
    // Every length up to the whole list, so that each tail (one to three left over) is met.
    for (size_t len : {r2.size(), r2.size() - 1, r2.size() - 2, r2.size() - 3, size_t{1}}) {
      std::vector<double> w(len), f(len);
      k.WAndGradFactors(static_cast<int>(len), r2.data(), w.data(), f.data());
      for (size_t n = 0; n < len; ++n) {
        double w1, f1;
        k.WAndGradFactor(std::sqrt(r2[n]), w1, f1);
        EXPECT_EQ(std::memcmp(&w[n], &w1, sizeof w1), 0)
            << SimdPathName(path) << ": W at r^2 = " << r2[n];
        EXPECT_EQ(std::memcmp(&f[n], &f1, sizeof f1), 0)
            << SimdPathName(path) << ": f at r^2 = " << r2[n];
      }
    }
  }
  SetSimdPath(was);
}

INSTANTIATE_TEST_SUITE_P(Both, Kernels,
                         ::testing::Values(KernelKind::kCubicSpline, KernelKind::kWendlandC2),
                         [](const ::testing::TestParamInfo<KernelKind>& p) {
                           return p.param == KernelKind::kWendlandC2 ? "wendland_c2"
                                                                     : "cubic_spline";
                         });

TEST(Kernel, WendlandIsTheC2Form) {
  // W(0) = 7 / (4 pi h^2), and at q = 1: 7 / (4 pi h^2) (1/2)^4 3.
  const double h = 0.7, s = 7.0 / (4.0 * std::acos(-1.0) * h * h);
  const Kernel2D k(h, KernelKind::kWendlandC2);
  EXPECT_DOUBLE_EQ(k.W(0), s);
  EXPECT_DOUBLE_EQ(k.W(h), s * 3.0 / 16.0);
  EXPECT_EQ(k.W(2 * h), 0.0);
  EXPECT_DOUBLE_EQ(k.dWdr(h), -5.0 * s / h / 8.0);
}

}  // namespace
}  // namespace droplab
