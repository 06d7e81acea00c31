#include "app/cli/plot_command.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "app/cli/sweep_plots.h"
#include "plot/chart.h"

namespace droplab {
namespace {

std::vector<std::string> SplitCommas(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}

// The columns x_name and y_name of a CSV with a header row, each value times its scale.
Curve ReadCurve(const std::string& spec, bool dashed, double x_scale, double y_scale) {
  const size_t eq = spec.find('=');
  const size_t c2 = spec.rfind(':'), c1 = c2 == std::string::npos ? c2 : spec.rfind(':', c2 - 1);
  if (eq == std::string::npos || c1 == std::string::npos || c1 < eq)
    throw std::runtime_error("--curve " + spec + ": expected LABEL=FILE:XCOL:YCOL");
  Curve c;
  c.label = spec.substr(0, eq);
  c.dashed = dashed;
  const std::string file = spec.substr(eq + 1, c1 - eq - 1);
  const std::string x_name = spec.substr(c1 + 1, c2 - c1 - 1), y_name = spec.substr(c2 + 1);
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file + ": cannot open");
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(file + ": empty, expected a header row");
  const std::vector<std::string> header = SplitCommas(line);
  int xi = -1, yi = -1;
  for (int k = 0; k < static_cast<int>(header.size()); ++k) {
    if (header[k] == x_name) xi = k;
    if (header[k] == y_name) yi = k;
  }
  for (const auto& [index, name] : {std::pair{xi, x_name}, std::pair{yi, y_name}})
    if (index < 0) throw std::runtime_error(file + ": no column named " + name + "; it has " + line);
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    const std::vector<std::string> cells = SplitCommas(line);
    double v[2];
    for (int k = 0; k < 2; ++k) {
      const int col = k ? yi : xi;
      char* end = nullptr;
      v[k] = col < static_cast<int>(cells.size()) ? std::strtod(cells[col].c_str(), &end) : NAN;
      if (end == nullptr || end == cells[col].c_str() || *end != '\0')
        throw std::runtime_error(file + ":" + std::to_string(number) + ": column " + header[col] +
                                 " is not a number");
    }
    c.x.push_back(v[0] * x_scale);
    c.y.push_back(v[1] * y_scale);
  }
  return c;
}

}  // namespace

int Plot(const PlotOptions& o) {
  const auto size = [&](int& w, int& h) {
    if (std::sscanf(o.size.c_str(), "%dx%d", &w, &h) != 2 || w < 200 || h < 150 || w > 8192 ||
        h > 8192)
      throw std::runtime_error("--size " + o.size + ": expected WxH from 200x150 to 8192x8192");
  };
  if (std::filesystem::is_directory(o.out)) {
    SweepPlotOptions sweep{o.out, o.x, o.y, o.figure};
    try {
      if (!o.size.empty()) size(sweep.width, sweep.height);
      if (!o.curves.empty() || !o.dashed.empty())
        throw std::runtime_error(o.out +
                                 " is a sweep's folder: --curve and --dashed are for "
                                 "a PNG's name");
    } catch (const std::exception& e) {
      std::fprintf(stderr, "droplab plot: %s\n", e.what());
      return 1;
    }
    return PlotSweep(sweep);
  }
  try {
    if (!o.x.empty() || !o.y.empty() || !o.figure.empty())
      throw std::runtime_error("--x, --y and --out are for a sweep's folder, and " + o.out +
                               " is none");
    Chart chart;
    chart.title = o.title;
    chart.x_label = o.x_label;
    chart.y_label = o.y_label;
    if (!o.size.empty()) size(chart.width, chart.height);
    // The k-th dashed curve takes the k-th solid curve's colour: a second opinion on it.
    for (size_t k = 0; k < o.curves.size(); ++k) {
      chart.curves.push_back(ReadCurve(o.curves[k], false, o.x_scale, o.y_scale));
      chart.curves.back().colour = static_cast<int>(k);
    }
    for (size_t k = 0; k < o.dashed.size(); ++k) {
      chart.curves.push_back(ReadCurve(o.dashed[k], true, o.x_scale, o.y_scale));
      chart.curves.back().colour = static_cast<int>(k);
    }
    if (chart.curves.empty()) throw std::runtime_error("nothing to plot: give --curve or --dashed");
    WriteChartPng(chart, o.out);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "droplab plot: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace droplab
