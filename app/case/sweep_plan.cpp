#include "app/case/sweep_plan.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "app/case/input_error.h"

namespace droplab {
namespace {

bool ParseNumber(const std::string& s, double& v) {
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return !s.empty() && *end == '\0' && std::isfinite(v);
}

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  size_t from = 0;
  for (;;) {
    const size_t at = s.find(sep, from);
    parts.push_back(s.substr(from, at == std::string::npos ? std::string::npos : at - from));
    if (at == std::string::npos) return parts;
    from = at + 1;
  }
}

}  // namespace

SweepAxis ParseSweepSet(const std::string& text) {
  const std::string where = "--set " + text + ": ";
  const size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(where + "expected KEY=LIST (a,b,c or start:stop:step)");
  SweepAxis axis;
  axis.key = text.substr(0, eq);
  const std::string list = text.substr(eq + 1);
  if (list.empty())
    throw InputError(where + "the list is empty; expected a,b,c or start:stop:step");
  const std::vector<std::string> range = Split(list, ':');
  if (range.size() > 1) {
    double start = 0, stop = 0, step = 0;
    if (range.size() != 3 || !ParseNumber(range[0], start) || !ParseNumber(range[1], stop) ||
        !ParseNumber(range[2], step))
      throw InputError(where + "expected start:stop:step, three numbers");
    if (step == 0 || (stop - start) / step < 0)
      throw InputError(where + "the step must be non-zero and lead from start to stop");
    const double steps = (stop - start) / step;
    if (steps + 1 > kMaxSweepRuns)
      throw InputError(where + "that is more than " + std::to_string(kMaxSweepRuns) + " values");
    const long count = static_cast<long>(std::floor(steps + 1e-6)) + 1;
    for (long k = 0; k < count; ++k) {
      char buf[32];
      // From start each time, so that the values do not drift by the sum of rounded steps.
      std::snprintf(buf, sizeof buf, "%.10g", start + static_cast<double>(k) * step);
      axis.values.push_back(buf);
    }
    return axis;
  }
  axis.values = Split(list, ',');
  for (const std::string& v : axis.values) {
    if (v.empty()) throw InputError(where + "an empty value in the list; expected a,b,c");
    if (v.find('/') != std::string::npos)
      throw InputError(where + "a value names a run's folder, so it cannot hold a '/'");
  }
  return axis;
}

std::vector<SweepRun> ExpandSweep(const std::vector<SweepAxis>& axes) {
  double total = 1;
  for (const SweepAxis& a : axes) total *= static_cast<double>(a.values.size());
  if (total > kMaxSweepRuns)
    throw InputError("--set: the lists make " + std::to_string(static_cast<long long>(total)) +
                     " runs, more than " + std::to_string(kMaxSweepRuns));
  std::vector<std::vector<std::string>> combinations(1);
  std::vector<std::string> keys;
  for (const SweepAxis& a : axes) {
    keys.push_back(a.key);
    std::vector<std::vector<std::string>> next;
    for (const std::vector<std::string>& c : combinations)
      for (const std::string& v : a.values) {
        next.push_back(c);
        next.back().push_back(v);
      }
    combinations = std::move(next);
  }
  std::vector<SweepRun> runs;
  for (const std::vector<std::string>& c : combinations) runs.push_back(RunOf(keys, c));
  return runs;
}

SweepRun RunOf(const std::vector<std::string>& keys, const std::vector<std::string>& values) {
  SweepRun r;
  for (size_t a = 0; a < keys.size(); ++a) {
    r.name += (a ? "," : "") + keys[a] + "=" + values[a];
    r.overrides.push_back(keys[a] + "=" + values[a]);
  }
  r.values = values;
  return r;
}

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> cells = Split(line, ',');
  if (line.empty()) cells.clear();
  return cells;
}

}  // namespace droplab
