// The state-file reader behind --restart refuses what would break the run, naming the line.
#include "app/case/state_file.h"

#include <gtest/gtest.h>

#include <sstream>

#include "app/case/case_file.h"
#include "support/test_paths.h"

namespace droplab {
namespace {

constexpr const char* kHead =
    "# DropLab state, version 1\n# time 1e-05\n# step 10\nx,y,vx,vy,rho,phase,ax,ay,cbar\n";

std::string Problem(const std::string& rows) {
  const Params p = LoadCase(test::CasePath("wetting")).params;
  std::istringstream in(kHead + rows);
  try {
    ReadState(in, "s.csv", p);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(StateFile, ReadsAGoodRowAndRefusesBadOnes) {
  EXPECT_EQ(Problem("1e-4,5e-5,0,0,1000,water,0,0,0\n"), "");
  struct Bad {
    const char* row;
    const char* message;
  };
  for (const Bad& b :
       {Bad{"nan,5e-5,0,0,1000,water,0,0,0\n",
            "s.csv:5: expected a finite number in column 1, got 'nan'"},
        Bad{"1e-4,5e-5,inf,0,1000,water,0,0,0\n", "column 3, got 'inf'"},
        Bad{"1e-4x,5e-5,0,0,1000,water,0,0,0\n", "column 1, got '1e-4x'"},
        Bad{"1e-4,5e-5,0,0,1000,mercury,0,0,0\n", "no phase named \"mercury\""},
        Bad{"1e-4,5e-5,0,0,-1,water,0,0,0\n", "density must be positive"},
        Bad{"1e-4,-1e-4,0,0,1000,water,0,0,0\n", "s.csv:5: the particle lies inside a wall"},
        Bad{"1e-4,5e-5,0,0,1000,water,0,0\n", "expected 9 comma-separated values"}}) {
    const std::string p = Problem(b.row);
    EXPECT_NE(p.find(b.message), std::string::npos) << b.row << " gave: " << p;
  }
  EXPECT_NE(Problem("").find("no particles in the state file"), std::string::npos);
}

}  // namespace
}  // namespace droplab
