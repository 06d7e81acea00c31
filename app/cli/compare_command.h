#pragma once
// `droplab compare EXPECTED.png ACTUAL.png [--diff DIFF.png] [--max-channel N] [--max-fraction F]`
// and `droplab compare DIR_A DIR_B [--diff DIR] ...`: frames compared pixel by pixel.
// Exit 0 within the tolerances, 1 when not (or frames missing or extra), 2 for unusable input.
namespace droplab {

int CompareCommand(int argc, char** argv);

}  // namespace droplab
