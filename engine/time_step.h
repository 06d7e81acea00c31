#pragma once
// The step is the smallest of four limits (METHOD.md section 4):
//   force      0.25 sqrt(h / max|a|)
//   capillary  0.25 sqrt(rho_min h^3 / (2 pi sigma))       (Brackbill 1992)
//   viscous    0.125 h^2 / nu_max                          (Morris 1997)
//   acoustic   C h / (c0 + max|v|), C = Params::acoustic_cfl (0.4 unless the case sets it)
//   drag       0.5 / the largest relaxation rate (the damping, a shear drive's rate): both are
//              explicit, dv/dt = -rate v, stable for rate dt < 2 (not binding in the cases)
// The leap-frog is stable for the linear acoustic waves of this discretisation up to
// C = 1.86 (the SPH gradient of the cubic spline at h = 1.5 dx reaches a wavenumber of only
// 0.72 / dx); the README's "Where the method differs" gives the measurements behind 0.4.
#include "params.h"
#include "state.h"

namespace droplab {

struct StepLimits {
  double force, capillary, viscous, acoustic, drag;
  double Min() const;
  const char* Limiting() const;  // "force", "capillary", "viscous", "acoustic" or "drag"
};

StepLimits ComputeStepLimits(const Params& params, const State& state);

}  // namespace droplab
