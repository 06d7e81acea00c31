#pragma once
// The particle state a run ends with, and a later run can start from (`--restart FILE`).
// Text, so that it can be read and plotted by anything:
//   # DropLab state, version 2
//   # time <simulated time, s>
//   # step <steps taken>
//   # wall_angle <k> <cos> <sin>   (one per wall particle whose angle a contact line set)
//   x,y,vx,vy,rho,phase,ax,ay,cbar,curvature   (SI units; phase by name)
//   one row per fluid particle, 17 significant digits. With the acceleration, smoothed colour
//   and curvature the next step starts from, and the wall angles the lines left, a restart
//   continues the run bit for bit (the contact lines read the last step's curvature, the wall
//   colour the last step's angles). Version 1 (no curvature, no wall angles) is still read.
// Wall particles are otherwise not stored: they never move, and are rebuilt from the case.
#include <istream>
#include <string>

#include "engine/params.h"
#include "engine/state.h"

namespace droplab {

void WriteStateFile(const std::string& path, const Params& params, const State& state);
// Throws InputError (case_file.h) naming the file and line on bad input.
State ReadStateFile(const std::string& path, const Params& params);
// The same from a stream; `path` names it in messages.
State ReadState(std::istream& in, const std::string& path, const Params& params);

}  // namespace droplab
