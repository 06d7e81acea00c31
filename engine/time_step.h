#pragma once
// The step is the smallest of four limits (METHOD.md section 4):
//   force      0.25 sqrt(h / max|a|)
//   capillary  0.25 sqrt(rho_min h^3 / (2 pi sigma))       (Brackbill 1992)
//   viscous    0.125 h^2 / nu_max                          (Morris 1997)
//   acoustic   0.25 h / (c0 + max|v|)
#include "params.h"
#include "state.h"

namespace droplab {

struct StepLimits {
  double force, capillary, viscous, acoustic;
  double Min() const;
  const char* Limiting() const;  // "force", "capillary", "viscous" or "acoustic"
};

StepLimits ComputeStepLimits(const Params& params, const State& state);

}  // namespace droplab
