#include "support/test_cases.h"

#include <gtest/gtest.h>

namespace droplab::test {

Params WaterOil(double dx) {
  Params p;
  p.dx = dx;
  p.phases = {{"water", kWaterRho, kWaterMu}, {"oil", kOilRho, kOilMu}};
  p.main_phase = 1;
  p.sigma = kSigma;
  return p;
}

Params OilDiscInWater(double dx, double size, double radius) {
  Params p = WaterOil(dx);
  p.domain_min = Vec2::Zero();
  p.domain_max = Vec2(size, size);
  p.periodic = {true, true};
  FillRegion water;
  water.phase = 0;
  water.min = p.domain_min;
  water.max = p.domain_max;
  FillRegion oil;
  oil.shape = Shape::kCircle;
  oil.phase = 1;
  oil.centre = Vec2(size / 2, size / 2);
  oil.radii = Vec2(radius, radius);
  p.fills = {water, oil};
  p.sound_speed = 20;
  return p;
}

void RunTo(Solver& solver, double t_end) {
  while (solver.state().time < t_end) {
    const auto err = solver.Step(t_end);
    ASSERT_FALSE(err.has_value()) << *err;
  }
}

}  // namespace droplab::test
