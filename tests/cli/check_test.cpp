// droplab check: what a run would be, without running it; the same refusals as run.
#include <gtest/gtest.h>

#include "app/cli/command_line.h"
#include "support/capture.h"
#include "support/test_paths.h"

namespace droplab {
namespace {

test::Captured Check(std::vector<std::string> args) {
  args.insert(args.begin(), {"droplab", "check"});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return test::Capture([&] { return Main(static_cast<int>(argv.size()), argv.data()); });
}

TEST(Check, PrintsWhatTheRunWouldBe) {
  const test::Captured r = Check({test::CasePath("wetting")});
  ASSERT_EQ(r.code, 0) << r.err;
  // METHOD.md section 5: 5100 fluid particles (448 of them oil) and 1620 wall particles;
  // h = 1.5 dx; the acoustic limit 0.4 h / c0 = 0.4 * 7.5e-6 / 20 s sets the first step, and
  // 0.6 ms of it are 4000 steps.
  for (const char* piece :
       {"particles: water 4652, oil 448, wall 1620 (6720 in all)", "h: 7.5e-06 m (1.5 dx)",
        "sound speed c0: 20 m/s", "first time step: 1.5e-07 s, set by the acoustic limit",
        "steps to time.end = 0.0006 s: about 4000", "output rows: 121 (every 5e-06 s)",
        "memory: about"})
    EXPECT_NE(r.out.find(piece), std::string::npos) << "'" << piece << "' not in:\n" << r.out;
  EXPECT_EQ(r.out.find("run time"), std::string::npos);
}

TEST(Check, TimeEstimatesTheRunFromAFewSteps) {
  const test::Captured r = Check({test::CasePath("tank"), "--time", "--threads", "1"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("run time: about"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("on 1 threads"), std::string::npos) << r.out;
}

TEST(Check, RefusesWhatRunRefusesWithTheSameMessage) {
  const test::Captured r = Check({test::CasePath("wetting"), "--set", "surface.sigma=inf"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--set surface.sigma=inf: surface.sigma: expected a finite number, got inf"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(Check({test::CasePath("wetting"), "--set", "time.output_interval=1e-30"}).code, 1);
  EXPECT_EQ(Check({test::CasePath("wetting"), "--bogus"}).code, 1);
  EXPECT_EQ(Check({}).code, 1);
}

}  // namespace
}  // namespace droplab
