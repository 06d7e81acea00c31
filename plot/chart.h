#pragma once
// Line charts as PNG files (cairo): curves of y against x with axes, ticks, labels and a legend,
// for the README's figures. Knows nothing of the solver; its input is numbers.
#include <string>
#include <vector>

namespace droplab {

struct Curve {
  std::string label;
  std::vector<double> x, y;  // the same length; non-finite points break the line
  bool dashed = false;
  bool markers = false;  // a dot at each point (a sweep's runs), as well as the line
  int colour = 0;  // index into the palette (Okabe-Ito, six colours)
};

struct Chart {
  std::string title, x_label, y_label;
  std::vector<Curve> curves;
  int width = 800, height = 480;  // pixels
};

// Ticks at 1, 2 or 5 times a power of ten covering [lo, hi], about `target` of them.
std::vector<double> NiceTicks(double lo, double hi, int target = 6);

// Throws std::runtime_error naming `path` when it cannot be written, or when no curve has a
// finite point.
void WriteChartPng(const Chart& chart, const std::string& path);

}  // namespace droplab
