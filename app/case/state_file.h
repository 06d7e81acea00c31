#pragma once
// The particle state a run ends with, and a later run can start from (`--restart FILE`).
// Text, so that it can be read and plotted by anything:
//   # DropLab state, version 1
//   # time <simulated time, s>
//   # step <steps taken>
//   x,y,vx,vy,rho,phase,ax,ay,cbar   (SI units; phase by name)
//   one row per fluid particle, 17 significant digits. With the acceleration and smoothed
//   colour the next step starts from, a restart continues the run bit for bit.
// Wall particles are not stored: they never move, and are rebuilt from the case.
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
