#pragma once
// The initial state of a case: fluid on a square lattice at cell centres, each cell given the phase
// of the last fill region that contains it (cells in none stay empty), and walls as layers of
// dummy particles on the same lattice outside the fluid box.
#include "params.h"
#include "state.h"

namespace droplab {

State BuildInitialState(const Params& params);

// Sets each wall particle's contact angle from its wall's (corners: the mean of both walls').
void AssignWallAngles(const Params& params, State& state);

// Give each fluid particle of `phase` the shear profile of `event` (METHOD.md section 5, case 4.3).
void ApplyShearEvent(const Params& params, const ShearEvent& event, State& state);
// Adds the pull of a kDrive event towards its profile to the accelerations (params.h).
void ApplyShearDrive(const Params& params, const ShearEvent& event, State& state);

}  // namespace droplab
