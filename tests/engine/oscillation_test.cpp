// The period and decay rate of a sampled damped oscillation (engine/oscillation.h).
#include "engine/oscillation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace droplab {
namespace {

struct Signal {
  std::vector<double> t, y;
};

Signal Damped(double period, double gamma, double offset, double noise, double dt, double end) {
  Signal s;
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, noise);
  const double omega = 2 * std::numbers::pi / period;
  for (double t = 0; t <= end; t += dt) {
    s.t.push_back(t);
    s.y.push_back(offset + 0.2 * std::exp(-gamma * t) * std::cos(omega * t + 0.3) +
                  (noise > 0 ? n(rng) : 0.0));
  }
  return s;
}

TEST(Oscillation, PeriodAndDecayOfADampedCosineWithAnOffset) {
  // The drop's numbers: T = 0.226 ms, gamma = 3800 / s, sampled every 2 us for 0.8 ms.
  const Signal s = Damped(0.226e-3, 3800, 0.01, 0, 2e-6, 0.8e-3);
  const Oscillation o = MeasureOscillation(s.t, s.y, 0);
  EXPECT_EQ(o.extrema, 7);
  EXPECT_NEAR(o.period / 0.226e-3, 1, 1e-3);
  EXPECT_NEAR(o.decay_rate / 3800, 1, 1e-2);
}

TEST(Oscillation, NoiseOfAFewPerCentOfTheLastSwingMovesItLittle) {
  const Signal s = Damped(0.226e-3, 3800, 0, 2e-4, 2e-6, 0.8e-3);
  const Oscillation o = MeasureOscillation(s.t, s.y, 0);
  EXPECT_EQ(o.extrema, 7);
  EXPECT_NEAR(o.period / 0.226e-3, 1, 5e-3);
  EXPECT_NEAR(o.decay_rate / 3800, 1, 5e-2);
}

TEST(Oscillation, SamplesBeforeFromAreLeftOut) {
  const Signal s = Damped(0.226e-3, 0, 0, 0, 2e-6, 0.8e-3);
  EXPECT_EQ(MeasureOscillation(s.t, s.y, 0.4e-3).extrema, 4);  // at 0.44, 0.55, 0.67, 0.78 ms
  EXPECT_NEAR(MeasureOscillation(s.t, s.y, 0.4e-3).decay_rate, 0, 1e-6 / 0.226e-3);
}

TEST(Oscillation, FewerThanThreeExtremaIsNaN) {
  const Signal s = Damped(1e-3, 0, 0, 0, 2e-6, 0.8e-3);
  const Oscillation o = MeasureOscillation(s.t, s.y, 0);
  EXPECT_LT(o.extrema, 3);
  EXPECT_TRUE(std::isnan(o.period));
}

}  // namespace
}  // namespace droplab
