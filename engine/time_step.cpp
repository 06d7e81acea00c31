#include "time_step.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace droplab {

double StepLimits::Min() const { return std::min({force, capillary, viscous, acoustic, drag}); }

const char* StepLimits::Limiting() const {
  const double m = Min();
  return m == force       ? "force"
         : m == capillary ? "capillary"
         : m == viscous   ? "viscous"
         : m == acoustic  ? "acoustic"
                          : "drag";
}

StepLimits ComputeStepLimits(const Params& p, const State& s) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double h = p.h();
  double a_max = 0, v_max = 0;
#pragma omp parallel for schedule(static) reduction(max : a_max, v_max)
  for (int i = 0; i < s.n_fluid; ++i) {
    a_max = std::max(a_max, s.accel[i].squaredNorm());
    v_max = std::max(v_max, s.vel[i].squaredNorm());
  }
  a_max = std::sqrt(a_max);
  v_max = std::sqrt(v_max);
  double nu_max = 0;
  for (const Phase& ph : p.phases) nu_max = std::max(nu_max, ph.viscosity / ph.rest_density);
  StepLimits l;
  l.force = a_max > 0 ? 0.25 * std::sqrt(h / a_max) : kInf;
  l.capillary =
      p.sigma > 0
          ? 0.25 * std::sqrt(p.MinRestDensity() * h * h * h / (2 * std::numbers::pi * p.sigma))
          : kInf;
  l.viscous = nu_max > 0 ? 0.125 * h * h / nu_max : kInf;
  l.acoustic = p.acoustic_cfl * h / (p.sound_speed + v_max);
  double rate = p.damping_rate;
  for (const ShearEvent& e : p.events)
    if (e.kind == ShearKind::kDrive) rate = std::max(rate, e.rate);
  l.drag = rate > 0 ? 0.5 / rate : kInf;
  return l;
}

}  // namespace droplab
