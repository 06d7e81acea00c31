// The engine thread applies commands between steps: pause stops simulated time, step advances
// exactly one step, a contact angle sent reaches the solver, run-until stops at that time.
#include "app/interactive/engine_thread.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "app/case/case_file.h"
#include "support/test_paths.h"

namespace droplab {
namespace {

Case Wetting() { return LoadCase(test::CasePath("wetting")); }

TEST(EngineThread, PauseStopsTimeAndStepAdvancesExactlyOne) {
  EngineThread engine(Wetting(), /*start_paused=*/false);
  // Running: wait for the first steps (a generous bound, so a broken engine fails, not hangs).
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (engine.Status().step < 3) {
    ASSERT_LT(std::chrono::steady_clock::now(), give_up) << "the engine took no steps";
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  engine.Send({EngineCommand::kPause});
  engine.WaitIdle();
  const EngineStatus a = engine.Status();
  EXPECT_TRUE(a.paused);
  EXPECT_GT(a.step, 0);
  // A command makes the paused engine go round its loop once; it must not step on the way.
  engine.Send({EngineCommand::kPause});
  engine.WaitIdle();
  const EngineStatus b = engine.Status();
  EXPECT_EQ(b.step, a.step);
  EXPECT_EQ(b.time, a.time);
  engine.Send({EngineCommand::kStep});
  engine.WaitIdle();
  const EngineStatus c = engine.Status();
  EXPECT_EQ(c.step, a.step + 1);
  EXPECT_GT(c.time, a.time);
  EXPECT_EQ(engine.LatestSnapshot().step, c.step);
}

TEST(EngineThread, ContactAngleReachesTheSolverBetweenSteps) {
  EngineThread engine(Wetting(), /*start_paused=*/true);
  engine.Send({"surface.contact_angle", 120.0});
  engine.Send({EngineCommand::kStep});
  engine.WaitIdle();
  const Params p = engine.CurrentParams();
  for (const WallSpec& w : p.walls) EXPECT_EQ(w.contact_angle_deg, 120.0);
}

TEST(EngineThread, RunUntilPausesAtThatTime) {
  EngineThread engine(Wetting(), /*start_paused=*/true);
  engine.Send({EngineCommand::kRunUntil, 5e-6});
  engine.WaitIdle();
  EXPECT_DOUBLE_EQ(engine.Status().time, 5e-6);
}

// A run until a time past time.end stops at the end and goes idle (it once waited forever).
TEST(EngineThread, RunUntilPastTheEndStopsAtTheEnd) {
  Case c = Wetting();
  c.run.t_end = 4e-6;
  EngineThread engine(c, /*start_paused=*/true);
  engine.Send({EngineCommand::kRunUntil, 1.0});
  engine.WaitIdle();
  EXPECT_DOUBLE_EQ(engine.Status().time, 4e-6);
  EXPECT_TRUE(engine.Status().paused);
}

// A new shear peak before the event is what the event imposes.
TEST(EngineThread, ShearPeakReachesThePendingEvent) {
  EngineThread engine(LoadCase(test::CasePath("shear")), /*start_paused=*/true);
  engine.Send({"events[].peak_speed", 0.5});
  engine.WaitIdle();
  ASSERT_EQ(engine.CurrentParams().events.size(), 1u);
  EXPECT_EQ(engine.CurrentParams().events[0].peak_speed, 0.5);
}

}  // namespace
}  // namespace droplab
