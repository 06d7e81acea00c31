#pragma once
// Reads back the summary.json a run wrote (outputs.h), for the sweeps that collect their runs'
// results. A reader of exactly the JSON that WriteSummary writes (objects, strings, numbers,
// null, true, false) rather than a JSON library, which the project does not otherwise need.
#include <map>
#include <string>
#include <vector>

namespace droplab {

struct SummaryFile {
  std::string status, message;
  double wall_time = 0;
  // The objects of name -> number: final, equilibrium, over_run, reference. A null is NaN.
  std::map<std::string, std::vector<std::pair<std::string, double>>> objects;
  // From over_run where it is there, else equilibrium (outputs.h, Measured); NaN when neither.
  double Measured(const std::string& quantity) const;
  double Get(const std::string& object, const std::string& name) const;  // NaN when absent
};

// Throws InputError naming the file and the place when it cannot be read or parsed.
SummaryFile ReadSummaryFile(const std::string& path);

}  // namespace droplab
