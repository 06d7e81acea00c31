#pragma once
// `droplab check CASE [--set KEY=VALUE]... [--time] [--threads N]`: loads and validates a case
// without running it and prints what the run would be: particles by phase and wall, the memory
// estimate and its limit, h, c0, the first time step and the limit that sets it, the steps to
// time.end, the rows of series.csv, and with --time an estimated run time from a few timed
// steps. Exit 0 for a valid case, 1 for an invalid one (the same messages as `run`).
namespace droplab {

int CheckCommand(int argc, char** argv);

}  // namespace droplab
