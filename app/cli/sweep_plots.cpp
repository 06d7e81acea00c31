#include "app/cli/sweep_plots.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "app/case/parameter_table.h"
#include "app/case/sweep_plan.h"
#include "engine/diagnostics.h"
#include "plot/chart.h"

namespace droplab {
namespace {

namespace fs = std::filesystem;

struct Table {
  std::string path;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int Column(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  }
  double Number(size_t row, int column) const {
    if (column < 0 || column >= static_cast<int>(rows[row].size())) return NAN;
    const std::string& cell = rows[row][column];
    char* end = nullptr;
    const double v = std::strtod(cell.c_str(), &end);
    return cell.empty() || *end != '\0' ? NAN : v;
  }
};

Table ReadTable(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  Table t;
  t.path = path;
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ": empty, expected a header row");
  t.header = SplitCsvLine(line);
  while (std::getline(in, line))
    if (!line.empty()) t.rows.push_back(SplitCsvLine(line));
  return t;
}

// "surface.contact_angle (deg)"; metres are shown in mm, like the diagnostics.
std::string KeyLabel(const std::string& key, double& scale) {
  std::string pattern = key;  // fill.1.radius -> fill[].radius
  for (const char* array : {"phases.", "fill.", "events."})
    if (pattern.rfind(array, 0) == 0) {
      const size_t dot = pattern.find('.', std::strlen(array));
      if (dot != std::string::npos)
        pattern = pattern.substr(0, std::strlen(array) - 1) + "[]" + pattern.substr(dot);
    }
  const Key* k = FindKey(pattern);
  std::string unit = k ? k->unit : "";
  scale = 1;
  if (unit == "m") unit = "mm", scale = 1e3;
  return unit.empty() ? key : key + " (" + unit + ")";
}

std::string QuantityLabel(const std::string& q) {
  const DiagnosticUnit u = UnitOf(q);
  return *u.unit ? q + " (" + u.unit + ")" : q;
}

struct Sweep {
  std::string dir;
  Table plan, table;                 // sweep_runs.csv, sweep.csv
  std::vector<std::string> varying;  // swept keys with more than one value
  std::string RunName(size_t r) const { return RunOf(plan.header, plan.rows[r]).name; }
  // The values of the varying keys other than `except`, as a legend shows them: each key by
  // its last part ("contact_angle = 60").
  std::string Group(size_t r, const std::string& except) const {
    std::string g;
    for (const std::string& key : varying)
      if (key != except)
        g += (g.empty() ? "" : ", ") + key.substr(key.rfind('.') + 1) + " = " +
             plan.rows[r][plan.Column(key)];
    return g;
  }
};

Sweep ReadSweep(const std::string& dir) {
  Sweep s;
  s.dir = dir;
  if (!fs::exists(dir + "/sweep_runs.csv"))
    throw std::runtime_error(dir +
                             ": not a sweep's folder (no sweep_runs.csv; droplab sweep "
                             "writes it)");
  s.plan = ReadTable(dir + "/sweep_runs.csv");
  s.table = ReadTable(dir + "/sweep.csv");
  if (s.table.rows.size() != s.plan.rows.size())
    throw std::runtime_error(dir + "/sweep.csv: " + std::to_string(s.table.rows.size()) +
                             " rows for " + std::to_string(s.plan.rows.size()) +
                             " runs; droplab sweep --collect " + dir + " rebuilds it");
  for (size_t a = 0; a < s.plan.header.size(); ++a) {
    std::vector<std::string> values;
    for (const auto& row : s.plan.rows) values.push_back(row[a]);
    std::sort(values.begin(), values.end());
    if (std::unique(values.begin(), values.end()) - values.begin() > 1)
      s.varying.push_back(s.plan.header[a]);
  }
  return s;
}

// y against the swept key x: measured with dots, the reference dashed, a pair a group.
Chart AgainstKey(const Sweep& s, const std::string& x, const std::string& y) {
  const int xc = s.plan.Column(x), yc = s.table.Column(y), rc = s.table.Column(y + "_reference");
  double x_scale = 1;
  Chart chart;
  chart.x_label = KeyLabel(x, x_scale);
  chart.y_label = QuantityLabel(y);
  chart.title = y + " against " + x + " (" + fs::path(s.dir).filename().string() + ")";
  const double y_scale = UnitOf(y).scale;
  std::vector<Curve> references;  // drawn, and listed, after the measured curves
  std::map<std::string, std::vector<size_t>> groups;
  std::vector<std::string> order;
  for (size_t r = 0; r < s.plan.rows.size(); ++r) {
    const std::string g = s.Group(r, x);
    if (!groups.count(g)) order.push_back(g);
    groups[g].push_back(r);
  }
  for (size_t k = 0; k < order.size(); ++k) {
    std::vector<size_t> runs = groups[order[k]];
    std::sort(runs.begin(), runs.end(),
              [&](size_t a, size_t b) { return s.plan.Number(a, xc) < s.plan.Number(b, xc); });
    Curve measured, reference;
    measured.label = order[k].empty() ? "simulation" : order[k];
    reference.label = order.size() == 1 ? "analytic" : k == 0 ? "dashed: analytic" : "";
    measured.markers = true;
    reference.dashed = true;
    measured.colour = reference.colour = static_cast<int>(k);
    for (size_t r : runs) {
      const double xv = s.plan.Number(r, xc) * x_scale;
      if (!std::isfinite(xv))
        throw std::runtime_error(x + ": the value " + s.plan.rows[r][xc] + " is not a number");
      measured.x.push_back(xv);
      measured.y.push_back(s.table.Number(r, yc) * y_scale);
      reference.x.push_back(xv);
      reference.y.push_back(s.table.Number(r, rc) * y_scale);
    }
    chart.curves.push_back(measured);
    if (rc >= 0) references.push_back(reference);
  }
  chart.curves.insert(chart.curves.end(), references.begin(), references.end());
  return chart;
}

// y of every run against time, from its series.csv, with its reference dashed.
Chart AgainstTime(const Sweep& s, const std::string& y) {
  Chart chart;
  chart.x_label = "t (ms)";
  chart.y_label = QuantityLabel(y);
  chart.title = y + " against time (" + fs::path(s.dir).filename().string() + ")";
  const double y_scale = UnitOf(y).scale;
  const int rc = s.table.Column(y + "_reference");
  std::vector<Curve> references;
  for (size_t r = 0; r < s.plan.rows.size(); ++r) {
    const std::string path = s.dir + "/" + s.RunName(r) + "/series.csv";
    if (!fs::exists(path)) continue;  // not run yet
    const Table series = ReadTable(path);
    const int tc = series.Column("t"), yc = series.Column(y);
    if (yc < 0) throw std::runtime_error(path + ": no column " + y);
    Curve c;
    c.label = s.Group(r, "");
    if (c.label.empty()) c.label = s.RunName(r);
    c.colour = static_cast<int>(r);
    for (size_t i = 0; i < series.rows.size(); ++i) {
      c.x.push_back(series.Number(i, tc) * 1e3);
      c.y.push_back(series.Number(i, yc) * y_scale);
    }
    const double ref = s.table.Number(r, rc) * y_scale;
    if (std::isfinite(ref) && !c.x.empty()) {
      Curve flat;
      flat.dashed = true;
      flat.colour = c.colour;
      flat.x = {c.x.front(), c.x.back()};
      flat.y = {ref, ref};
      references.push_back(flat);
    }
    chart.curves.push_back(c);
  }
  // After the runs, the first of them named for all in the legend.
  if (!references.empty()) references.front().label = "dashed: analytic";
  chart.curves.insert(chart.curves.end(), references.begin(), references.end());
  return chart;
}

}  // namespace

int PlotSweep(const SweepPlotOptions& o) {
  try {
    const Sweep s = ReadSweep(o.dir);
    std::vector<std::string> xs, ys;
    if (!o.x.empty()) {
      if (o.x != "t" && s.plan.Column(o.x) < 0)
        throw std::runtime_error("--x " + o.x + ": not a swept key of " + o.dir + " (it sweeps " +
                                 [&] {
                                   std::string k;
                                   for (const auto& h : s.plan.header)
                                     k += (k.empty() ? "" : ", ") + h;
                                   return k;
                                 }() +
                                 "), nor t");
      xs = {o.x};
    } else {
      xs = s.varying;
      xs.push_back("t");
    }
    if (!o.y.empty()) {
      if (s.table.Column(o.y) < 0)
        throw std::runtime_error("--y " + o.y + ": no such quantity in " + o.dir + "/sweep.csv");
      ys = {o.y};
    } else {
      for (const std::string& h : s.table.header)
        if (h.size() > 10 && h.compare(h.size() - 10, 10, "_reference") == 0)
          ys.push_back(h.substr(0, h.size() - 10));
      if (ys.empty())
        throw std::runtime_error(o.dir + ": no quantity with a reference; choose one with --y");
    }
    if (!o.out.empty() && xs.size() * ys.size() != 1)
      throw std::runtime_error("--out names one figure, and these options make " +
                               std::to_string(xs.size() * ys.size()) + "; give --x and --y");
    if (o.out.empty()) fs::create_directories(o.dir + "/plots");
    for (const std::string& x : xs)
      for (const std::string& y : ys) {
        Chart chart = x == "t" ? AgainstTime(s, y) : AgainstKey(s, x, y);
        chart.width = o.width;
        chart.height = o.height;
        const std::string path =
            !o.out.empty() ? o.out
                           : o.dir + "/plots/" + y + "_vs_" + (x == "t" ? "time" : x) + ".png";
        WriteChartPng(chart, path);
        std::printf("%s\n", path.c_str());
      }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "droplab plot: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace droplab
