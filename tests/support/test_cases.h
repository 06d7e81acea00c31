#pragma once
// Cases built in code for the engine tests, with the paper's materials (METHOD.md table 1).
#include "engine/params.h"
#include "engine/solver.h"

namespace droplab::test {

inline constexpr double kSigma = 0.050475;
inline constexpr double kWaterRho = 1000, kWaterMu = 1.002e-3;
inline constexpr double kOilRho = 819, kOilMu = 3.16e-3;

// Water (phase 0) and oil (phase 1), oil the main phase.
Params WaterOil(double dx);
// A periodic box [0, size]^2 of water with an oil disc of `radius` at its centre.
Params OilDiscInWater(double dx, double size, double radius);

// Runs until t_end (no outputs); fails the test on a blow-up.
void RunTo(Solver& solver, double t_end);

}  // namespace droplab::test
