#pragma once
// The runs of a parameter sweep (`droplab sweep`, README "Studies"): each `--set KEY=LIST`
// gives a key its values, and the runs are every combination of them, the first key varying
// slowest. A LIST is `a,b,c` or `start:stop:step` (stop included when the steps land on it
// within a millionth of a step); a single value is a list of one.
#include <string>
#include <vector>

namespace droplab {

struct SweepAxis {
  std::string key;
  std::vector<std::string> values;  // as they go to --set
};

struct SweepRun {
  std::string name;                    // its folder: "KEY=VALUE,KEY=VALUE" in --set order
  std::vector<std::string> overrides;  // KEY=VALUE
  std::vector<std::string> values;     // one per axis
};

// More runs than this are refused: a typo in a step (0.0001 for 1) would otherwise ask for
// millions of folders.
constexpr size_t kMaxSweepRuns = 10000;

// Parses "KEY=LIST"; throws InputError naming the option and what was expected.
SweepAxis ParseSweepSet(const std::string& text);
// The run of these values, one a key: its folder's name and its overrides.
SweepRun RunOf(const std::vector<std::string>& keys, const std::vector<std::string>& values);
// Every combination, first axis slowest; throws InputError beyond kMaxSweepRuns.
std::vector<SweepRun> ExpandSweep(const std::vector<SweepAxis>& axes);

// The cells of a line of sweep_runs.csv or sweep.csv: split at every comma, a trailing comma
// ending in an empty cell. Neither file quotes: no value can hold a comma (ParseSweepSet).
std::vector<std::string> SplitCsvLine(const std::string& line);

}  // namespace droplab
