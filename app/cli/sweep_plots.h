#pragma once
// `droplab plot DIR` (README, "Studies"): the figures of a sweep's folder (sweep.h), drawn with
// plot/chart.h. Against a swept key: each quantity's measured value (solid, a dot a run) with
// its analytic reference (dashed), one pair of curves for each combination of the other swept
// keys (the paper's figures 6/7 and 13). Against time: a diagnostic of every run from its
// series.csv, with its reference dashed (figure 12).
#include <string>

namespace droplab {

struct SweepPlotOptions {
  std::string dir;
  std::string x;    // a swept key, or "t"; empty: every swept key with several values, and t
  std::string y;    // a diagnostic; empty: every one with a reference
  std::string out;  // one figure's PNG; empty: DIR/plots/Y_vs_X.png each
  int width = 1280, height = 720;
};

// 0 when the figures are written; 1 with a message when DIR is not a sweep, a name is unknown
// or --out would get more than one figure.
int PlotSweep(const SweepPlotOptions& options);

}  // namespace droplab
