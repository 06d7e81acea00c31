#include "app/cli/sweep_collect.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>

#include "app/case/input_error.h"
#include "app/case/outputs.h"
#include "app/case/summary_file.h"

namespace droplab {
namespace {

namespace fs = std::filesystem;

bool Done(const std::string& run_dir) {
  const std::string summary = run_dir + "/summary.json";
  if (!fs::exists(summary)) return false;
  try {
    return ReadSummaryFile(summary).status == "done";
  } catch (const InputError&) {
    return false;
  }
}

std::string Cell(double v) {
  if (std::isnan(v)) return "nan";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

}  // namespace

std::vector<size_t> RunsNotDone(const std::string& dir, const std::vector<SweepRun>& runs) {
  std::vector<size_t> todo;
  for (size_t k = 0; k < runs.size(); ++k)
    if (!Done(dir + "/" + runs[k].name)) todo.push_back(k);
  return todo;
}

void WriteSweepPlan(const std::string& dir, const std::vector<SweepAxis>& axes,
                    const std::vector<SweepRun>& runs) {
  std::string text;
  for (size_t a = 0; a < axes.size(); ++a) text += (a ? "," : "") + axes[a].key;
  text += "\n";
  for (const SweepRun& r : runs) {
    for (size_t a = 0; a < r.values.size(); ++a) text += (a ? "," : "") + r.values[a];
    text += "\n";
  }
  WriteFileAtomically(dir + "/" + kSweepPlanFile, text);
}

std::vector<SweepAxis> ReadSweepPlan(const std::string& dir, std::vector<SweepRun>& runs) {
  const std::string path = dir + "/" + kSweepPlanFile;
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the sweep's plan (is " + dir + " a sweep?)");
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> keys = SplitCsvLine(line);
  std::vector<SweepAxis> axes;
  for (const std::string& key : keys) axes.push_back({key, {}});
  if (axes.empty()) throw InputError(path + ":1: expected the swept keys");
  int row = 1;
  while (std::getline(in, line)) {
    ++row;
    const std::vector<std::string> values = SplitCsvLine(line);
    if (values.size() != axes.size())
      throw InputError(path + ":" + std::to_string(row) + ": expected " +
                       std::to_string(axes.size()) + " values");
    runs.push_back(RunOf(keys, values));
  }
  return axes;
}

SweepTally WriteSweepCsv(const std::string& dir) {
  std::vector<SweepRun> runs;
  const std::vector<SweepAxis> axes = ReadSweepPlan(dir, runs);
  std::vector<std::optional<SummaryFile>> summaries;
  std::vector<std::string> quantities, referenced;
  const auto add = [](std::vector<std::string>& list, const std::string& q) {
    if (std::find(list.begin(), list.end(), q) == list.end()) list.push_back(q);
  };
  for (const SweepRun& r : runs) {
    const std::string path = dir + "/" + r.name + "/summary.json";
    if (!fs::exists(path)) {
      summaries.emplace_back();
      continue;
    }
    SummaryFile s = ReadSummaryFile(path);
    for (const char* object : {"equilibrium", "over_run"})
      if (s.objects.count(object))
        for (const auto& [q, v] : s.objects.at(object)) add(quantities, q);
    if (s.objects.count("reference"))
      for (const auto& [q, v] : s.objects.at("reference")) add(referenced, q);
    summaries.push_back(std::move(s));
  }
  std::string text;
  for (const SweepAxis& a : axes) text += a.key + ",";
  text += "status,wall_time";
  for (const std::string& q : quantities) {
    text += "," + q;
    if (std::count(referenced.begin(), referenced.end(), q))
      text += "," + q + "_reference," + q + "_error";
  }
  text += "\n";
  SweepTally tally;
  for (size_t k = 0; k < runs.size(); ++k) {
    for (const std::string& v : runs[k].values) text += v + ",";
    const std::optional<SummaryFile>& s = summaries[k];
    if (!s) {
      ++tally.missing;
      text += "missing,";
    } else {
      (s->status == "done" ? tally.done : tally.other) += 1;
      text += s->status + "," + Cell(s->wall_time);
    }
    // An empty cell where the run has not written its summary.
    const auto cell = [&](double v) {
      text += ',';
      if (s) text += Cell(v);
    };
    for (const std::string& q : quantities) {
      const double m = s ? s->Measured(q) : NAN;
      cell(m);
      if (std::count(referenced.begin(), referenced.end(), q)) {
        const double ref = s ? s->Get("reference", q) : NAN;
        cell(ref);
        cell(m - ref);
      }
    }
    text += "\n";
  }
  WriteFileAtomically(dir + "/sweep.csv", text);
  return tally;
}

}  // namespace droplab
