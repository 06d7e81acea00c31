#pragma once
// `droplab plot OUT.png --curve LABEL=FILE:XCOL:YCOL ...`: a line chart of columns of CSV files
// (a run's series.csv, or any CSV with a header row of names), for the README's figures.
// `droplab plot DIR [--x KEY] [--y DIAGNOSTIC] [--out FILE.png]`: the figures of a sweep's
// folder (sweep_plots.h).
#include <string>
#include <vector>

namespace droplab {

struct PlotOptions {
  std::string out;  // the PNG, or a sweep's folder
  // LABEL=FILE:XCOL:YCOL each; the k-th dashed curve is drawn in the k-th solid one's colour.
  std::vector<std::string> curves, dashed;
  std::string title, x_label, y_label;
  double x_scale = 1, y_scale = 1;  // the columns' values are multiplied by these
  std::string size;                 // WxH; empty: 800x480, or 1280x720 for a sweep's figures
  std::string x, y, figure;         // a sweep's folder: --x, --y and --out (sweep_plots.h)
};

// 0 when the PNG is written; 1, with a message naming the file, column or line, when an input
// cannot be read.
int Plot(const PlotOptions& options);

}  // namespace droplab
