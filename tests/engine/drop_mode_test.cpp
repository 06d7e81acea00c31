// The viscous drop mode of engine/drop_mode.h and the Bessel ratios under it: identities they must
// satisfy and limits they must reach (README, "Convergence", derives the mode).
#include "engine/drop_mode.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "engine/bessel.h"
#include "engine/oscillation.h"

namespace droplab {
namespace {

constexpr double kPi = std::numbers::pi;

// The paper's drop: oil in water, R = 0.06 mm.
DropFluids PaperDrop(double viscosity_scale = 1.0) {
  return {0.06e-3,  819.0, 3.16e-3 * viscosity_scale, 1000.0, 1.002e-3 * viscosity_scale,
          0.050475, 2};
}

TEST(Bessel, MatchesTabulatedValuesOnTheRealAxis) {
  // Abramowitz & Stegun table 9.8: I_2(1) = 0.1357476698, K_2(1) = 1.6248388986.
  EXPECT_NEAR(ScaledBesselI(2, 1.0).real() * std::exp(1.0), 0.1357476698, 1e-9);
  EXPECT_NEAR(ScaledBesselK(2, 1.0).real() * std::exp(-1.0), 1.6248388986, 1e-9);
}

TEST(Bessel, WronskianHoldsOnBothSidesOfTheSeriesSwitch) {
  // I_n K_n' - I_n' K_n = -1 / z for every z; the integral (|z| < 15) and Hankel's series
  // (|z| >= 15) each give it to 1e-13 here.
  for (const Complex z : {Complex(1, 1), Complex(3, 8), Complex(10, 10), Complex(14.9, 2),
                          Complex(15.1, 2), Complex(30, 40), Complex(2, 14)}) {
    for (int n : {1, 2, 3}) {
      const Complex w = ScaledBesselI(n, z) * ScaledBesselK(n, z) *
                        (BesselKLogDerivative(n, z) - BesselILogDerivative(n, z)) * z;
      EXPECT_NEAR(w.real(), -1.0, 1e-12) << "n " << n << " z " << z;
      EXPECT_NEAR(w.imag(), 0.0, 1e-12) << "n " << n << " z " << z;
    }
  }
}

TEST(DropMode, ReachesLambsModeAsViscosityVanishes) {
  const DropFluids f = PaperDrop(1e-6);
  const std::complex<double> s = NormalMode(f);
  EXPECT_NEAR(s.imag() / std::sqrt(InviscidOmega2(f)), 1.0, 1e-3);
  EXPECT_GT(-s.real(), 0.0);
}

TEST(DropMode, InterfaceLayerDampsAsTheSquareRootOfViscosity) {
  // Where the layer sqrt(2 nu / omega) is thin its dissipation, not the potential flow's, sets
  // the decay, which then grows as sqrt(nu): a hundredth of the viscosity, a tenth of the decay.
  const double g1 = -NormalMode(PaperDrop(1e-4)).real(), g2 = -NormalMode(PaperDrop(1e-6)).real();
  EXPECT_NEAR(g1 / g2, 10.0, 0.2);
  EXPECT_GT(g1, 10 * PotentialFlowDecay(PaperDrop(1e-4)));
}

TEST(DropMode, StartFromRestRingsAtTheNormalMode) {
  // The oscillation runs' reading (extrema from a quarter period on, samples every 2 us, 0.6 ms)
  // of the linear start from rest gives the least damped mode's period and decay.
  const DropFluids f = PaperDrop();
  const std::complex<double> s = NormalMode(f);
  const double period = 2 * kPi / s.imag();
  std::vector<double> t = {0.0}, y = {1.0};
  for (int k = 1; k <= 300; ++k) {
    t.push_back(k * 2e-6);
    y.push_back(ShapeFromRest(f, t.back()));
  }
  EXPECT_NEAR(y[1], 1.0, 0.01);  // at rest at first: the shape has barely moved in 2 us
  const Oscillation o = MeasureOscillation(t, y, 0.25 * period);
  EXPECT_NEAR(o.period / period, 1.0, 0.002);
  EXPECT_NEAR(o.decay_rate / -s.real(), 1.0, 0.01);
  // The paper's drop: the layer lengthens the period by 9 % over the potential flow's.
  const double w0 = std::sqrt(InviscidOmega2(f)), g = PotentialFlowDecay(f);
  EXPECT_GT(period, 1.08 * 2 * kPi / std::sqrt(w0 * w0 - g * g));
}

TEST(DropMode, PeriodicBoxAddsTheImagesInertia) {
  // G_4 of the square lattice is varpi^4 / 15, varpi = Gamma(1/4)^2 / (2 sqrt(2 pi)) the
  // lemniscate constant; with b = 3 G_4 (R / L)^4 the period grows by
  // sqrt((rho_1 + rho_2 (1 + b) / (1 - b)) / (rho_1 + rho_2)).
  const DropFluids f = PaperDrop();
  const double varpi = std::pow(std::tgamma(0.25), 2) / (2 * std::sqrt(2 * kPi));
  const double b = 3 * std::pow(varpi, 4) / 15 * std::pow(1.0 / 8.0, 4);
  const double expected = std::sqrt((819.0 + 1000.0 * (1 + b) / (1 - b)) / (819.0 + 1000.0));
  EXPECT_NEAR(PeriodicBoxPeriodFactor(f, 8 * f.radius), expected, 1e-6);
  EXPECT_NEAR(PeriodicBoxPeriodFactor(f, 1e3 * f.radius), 1.0, 1e-10);  // b = 1e-11 there
}

}  // namespace
}  // namespace droplab
