#pragma once
// What a case will cost before anything is allocated: particle counts from the lattice alone,
// and the memory of a run from the sizes of the arrays it keeps (engine/state.h and
// engine/neighbours.h). The loader refuses a case whose estimate passes the limit
// (`limits.memory_gb`, default half the machine's memory), so that a mistyped spacing cannot
// fill the machine.
#include "app/case/parameter_table.h"

namespace droplab {

struct CaseEstimate {
  double fluid_sites = 0;  // lattice cells of the fluid box: at most this many fluid particles
  double wall = 0;         // wall particles
  double rows = 0;         // rows of series.csv: the start, every output interval, the end
  double bytes = 0;        // memory of the particles' arrays and the neighbour lists
};

// Counts in double: a spacing of 1e-8 m gives more cells than an int holds.
CaseEstimate EstimateCase(const Case& c);
// Half of the machine's physical memory, in bytes.
double DefaultMemoryLimit();

}  // namespace droplab
