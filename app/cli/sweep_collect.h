#pragma once
// What a sweep leaves in its folder and reads back (`droplab sweep`, README "Studies"): the plan,
// DIR/sweep_runs.csv (a header of the swept keys, then one row of values a run, from which
// `--collect` rebuilds the runs' folder names, sweep_plan.h), and DIR/sweep.csv, one row a run,
// collected from the runs' summaries.
#include <cstddef>
#include <string>
#include <vector>

#include "app/case/sweep_plan.h"

namespace droplab {

inline constexpr const char* kSweepPlanFile = "sweep_runs.csv";

void WriteSweepPlan(const std::string& dir, const std::vector<SweepAxis>& axes,
                    const std::vector<SweepRun>& runs);
// The plan's axes (without their values), its runs appended to `runs`; InputError naming the
// file and line where it is not a plan.
std::vector<SweepAxis> ReadSweepPlan(const std::string& dir, std::vector<SweepRun>& runs);

// The runs (by index) whose summary does not say done: what a sweep started again still runs.
std::vector<size_t> RunsNotDone(const std::string& dir, const std::vector<SweepRun>& runs);

struct SweepTally {
  int done = 0, missing = 0, other = 0;
};

// DIR/sweep.csv from the plan and each run's summary.json: the swept values, status ("missing"
// for a run that has not written its summary), wall time, and for each quantity of the summaries
// the measured value (over_run, else the equilibrium mean) with, where the run has one, its
// reference and the error (measured - reference).
SweepTally WriteSweepCsv(const std::string& dir);

}  // namespace droplab
