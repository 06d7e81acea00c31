// The run driver every command steps through: it lands on each stop time and on time.end, a
// step toward `until` is not a stop, Ctrl-C under an InterruptGuard becomes a stop, and a
// blown-up state is stepped no further.
#include "app/case/run_driver.h"

#include <gtest/gtest.h>

#include <csignal>
#include <vector>

#include "app/case/case_file.h"
#include "support/test_paths.h"

namespace droplab {
namespace {

Solver WettingSolver(std::vector<std::string> sets) {
  return Solver(LoadCase(test::CasePath("wetting"), sets).params);
}

TEST(RunDriver, LandsOnEveryIntervalAndOnTheEnd) {
  Solver solver = WettingSolver({});
  RunDriver driver(solver, 1.5e-6, 4e-6);
  std::vector<double> stops;
  EXPECT_EQ(driver.Run([&] { stops.push_back(solver.state().time); }, nullptr), RunStatus::kDone);
  const std::vector<double> expected = {0, 1.5e-6, 3e-6, 4e-6};
  ASSERT_EQ(stops.size(), expected.size());
  for (size_t k = 0; k < stops.size(); ++k) EXPECT_NEAR(stops[k], expected[k], 1e-18) << k;
  EXPECT_TRUE(driver.AtEnd());
}

TEST(RunDriver, AStepTowardUntilLandsOnItAndIsNotAStop) {
  Solver solver = WettingSolver({});
  RunDriver driver(solver, 0, 4e-6);  // stops only at the end
  int stops = 0;
  while (solver.state().time < 2e-6) stops += driver.Step(2e-6);
  EXPECT_EQ(solver.state().time, 2e-6);
  EXPECT_EQ(stops, 0);
  while (!driver.AtEnd()) stops += driver.Step();
  EXPECT_EQ(solver.state().time, 4e-6);
  EXPECT_EQ(stops, 1);
  // Past the end (a single step in the interactive application) nothing limits a step.
  EXPECT_FALSE(driver.Step());
  EXPECT_GT(solver.state().time, 4e-6);
}

TEST(RunDriver, CtrlCUnderAGuardStopsTheRunAndTheGuardRestoresTheDefault) {
  Solver solver = WettingSolver({});
  RunDriver driver(solver, 1e-6, 1e-5);
  int stops = 0;
  {
    InterruptGuard guard;
    EXPECT_FALSE(InterruptGuard::Interrupted());
    const RunStatus status = driver.Run(
        [&] {
          if (++stops == 3) std::raise(SIGINT);
        },
        nullptr);
    EXPECT_EQ(status, RunStatus::kInterrupted);
    EXPECT_TRUE(InterruptGuard::Interrupted());
  }
  EXPECT_FALSE(InterruptGuard::Interrupted());
  EXPECT_EQ(stops, 3);
  EXPECT_NEAR(solver.state().time, 2e-6, 1e-18);
  EXPECT_NE(driver.message().find("at t = "), std::string::npos) << driver.message();
  EXPECT_EQ(ExitCode(driver.status()), 130);
  struct sigaction now {};
  sigaction(SIGINT, nullptr, &now);
  EXPECT_EQ(now.sa_handler, SIG_DFL);
}

TEST(RunDriver, ABlownUpStateIsSteppedNoFurther) {
  // c0 = 2 m/s is far too soft for the wetting start: the density error passes 10 %.
  Solver solver = WettingSolver({"eos.sound_speed=2"});
  RunDriver driver(solver, 1e-6, 0.1e-3);
  EXPECT_EQ(driver.Run([] {}, nullptr), RunStatus::kBlewUp);
  EXPECT_NE(driver.message().find(", step "), std::string::npos) << driver.message();
  const long long step = solver.state().step;
  EXPECT_FALSE(driver.Step());
  EXPECT_EQ(solver.state().step, step);
  EXPECT_EQ(ExitCode(driver.status()), 3);
}

}  // namespace
}  // namespace droplab
