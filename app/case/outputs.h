#pragma once
// The files of a run (documented in README.md, "Output files"):
//   series.csv   a header row, then one row per output interval: t and the case's diagnostics
//   summary.json counts, speed, and the final, equilibrium and reference values
// Rows are flushed as they are written, and summary.json is written to a temporary name and
// renamed, so whatever a stopped run leaves behind is complete and valid.
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "app/case/run_driver.h"
#include "engine/diagnostics.h"

namespace droplab {

class SeriesWriter {
 public:
  // Throws std::runtime_error naming the file when it cannot be created.
  SeriesWriter(const std::string& path, const std::vector<std::string>& names);
  ~SeriesWriter();
  SeriesWriter(const SeriesWriter&) = delete;
  SeriesWriter& operator=(const SeriesWriter&) = delete;
  void Write(double t, const Diagnostics& d);

 private:
  std::FILE* file_;
};

// A time series kept in memory to average its last part.
struct Series {
  std::vector<double> t;
  std::vector<Diagnostics> rows;
  // Mean of each diagnostic over rows with t >= from. A diagnostic can be undefined in a row
  // (no 0.5 crossing of cbar where the tank's level is sought, say): those rows are left out
  // of its mean and counted in `undefined`, so the summary can say so.
  struct Window {
    Diagnostics mean, undefined;  // undefined: rows without a value, for each diagnostic
    int rows = 0;
  };
  Window MeanFrom(double from) const;
};

struct RunSummary {
  std::string case_name, case_path, message;
  RunStatus status = RunStatus::kDone;
  std::vector<std::pair<std::string, int>> particles;  // by phase name, then "wall"
  long long steps = 0;
  double simulated_time = 0, wall_time = 0, particle_steps_per_second = 0;
  int threads = 0;
  std::string simd;  // the instruction set of the solver's vector loops (engine/simd.h)
  double sound_speed = 0, dx = 0;
  double equilibrium_from = 0, equilibrium_to = 0;
  Diagnostics final_values, reference;
  Series::Window equilibrium;
  // Measured over the whole run rather than averaged at its end: the period and decay_rate of a
  // free drop's deformation when it starts as an ellipse (engine/oscillation.h).
  // Drops: contact_drift, the largest distance either contact point moved from where it was in
  // the first row (m).
  Diagnostics over_run;
  double detached_at = std::numeric_limits<double>::quiet_NaN();  // s: wall_fraction first 0
  // Wall seconds by solver stage (Profile), then "outside the solver" (outputs, progress);
  // empty unless the run was profiled.
  std::vector<std::pair<std::string, double>> profile;
};

// A quantity as the tables compare it: from over_run where it is measured there, else the
// equilibrium mean (NaN when neither has it).
double Measured(const RunSummary& summary, const std::string& quantity);

// Writes path atomically (temporary file, then rename). Throws std::runtime_error on failure.
void WriteSummary(const std::string& path, const RunSummary& s);
void WriteFileAtomically(const std::string& path, const std::string& text);

}  // namespace droplab
