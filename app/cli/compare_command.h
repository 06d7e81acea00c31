#pragma once
// `droplab compare EXPECTED.png ACTUAL.png` and `droplab compare DIR_A DIR_B`: frames compared
// pixel by pixel. Exit 0 within the tolerances, 1 when not (or frames missing or extra), 2 for
// unusable input.
#include <string>

namespace droplab {

struct CompareOptions {
  std::string expected, actual;
  std::string diff;         // a PNG, or for folders a folder (default ACTUAL_diff)
  int max_channel = 0;      // a pixel differs when a channel differs by more than this
  double max_fraction = 0;  // the frames match while at most this fraction of pixels differs
};

int Compare(const CompareOptions& options);

}  // namespace droplab
