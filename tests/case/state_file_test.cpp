// The state-file reader behind --restart refuses what would break the run, naming the line.
#include "app/case/state_file.h"

#include <gtest/gtest.h>

#include <sstream>

#include "app/case/case_file.h"
#include "engine/setup.h"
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

// Version 2 adds the curvature and the wall angles the contact lines set.
State ReadV2(const Params& p, const std::string& head, const std::string& rows) {
  std::istringstream in("# DropLab state, version 2\n# time 1e-05\n# step 10\n" + head +
                        "x,y,vx,vy,rho,phase,ax,ay,cbar,curvature\n" + rows);
  return ReadState(in, "s.csv", p);
}

std::string ProblemV2(const std::string& head, const std::string& rows) {
  try {
    ReadV2(LoadCase(test::CasePath("wetting")).params, head, rows);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(StateFile, ReadsVersion2WithCurvatureAndWallAngles) {
  Params p = LoadCase(test::CasePath("wetting")).params;
  const std::string row = "1e-4,5e-5,0,0,1000,water,0,0,0,250\n";
  const State walls = BuildInitialState(p);
  int k = 0;
  while (walls.wall_side[k] != kBottom) ++k;
  const std::string angle = "# wall_angle " + std::to_string(k) + " 0.25 0.96824583655185426\n";
  EXPECT_EQ(ReadV2(p, "", row).curvature[0], 250.0);
  // The stored angle is taken only where this case's lines set the angles.
  p.contact_model = ContactModel::kAngle;
  EXPECT_EQ(ReadV2(p, angle, row).wall_cos[k], walls.wall_cos[k]);
  p.contact_model = ContactModel::kForce;
  EXPECT_EQ(ReadV2(p, angle, row).wall_cos[k], 0.25);
  p.contact_model = ContactModel::kAngle;
  p.walls[kBottom].receding_angle_deg = 50;
  p.walls[kBottom].advancing_angle_deg = 70;
  EXPECT_EQ(ReadV2(p, angle, row).wall_cos[k], 0.25);

  EXPECT_NE(ProblemV2("", "1e-4,5e-5,0,0,1000,water,0,0,0\n")
                .find("s.csv:5: expected 10 comma-separated values"),
            std::string::npos);
  EXPECT_NE(ProblemV2("", "1e-4,5e-5,0,0,1000,water,0,0,0,nan\n").find("column 10, got 'nan'"),
            std::string::npos);
  for (const char* bad : {"# wall_angle 3 2 0\n", "# wall_angle -1 0.5 0.5\n",
                          "# wall_angle 3 0.5\n", "# wall_angle 3 0.5 0.5 7\n"})
    EXPECT_NE(ProblemV2(bad, row).find("s.csv:4: expected '# wall_angle K COS SIN'"),
              std::string::npos)
        << bad;
  EXPECT_NE(ProblemV2("# wall_angle 999999 0.5 0.5\n", row)
                .find("s.csv:4: no wall particle 999999 in the case"),
            std::string::npos);
}

}  // namespace
}  // namespace droplab
