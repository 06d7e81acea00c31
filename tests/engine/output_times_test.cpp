// Output times are k * interval computed from k, and a stop that rounding puts a few ulps from
// an output or event time is that time: no extra frame or row, no step of 1e-20 s.
#include "engine/output_times.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "app/case/case_file.h"
#include "engine/solver.h"
#include "support/test_paths.h"

namespace droplab {
namespace {

// Walks the stops from 0 the way run and record do, landing on each exactly.
std::vector<double> Stops(double interval, double t_end, double tolerance) {
  const OutputTimes times(interval, t_end, tolerance);
  std::vector<double> stops = {0.0};
  while (stops.back() < t_end) stops.push_back(times.NextAfter(stops.back()));
  return stops;
}

TEST(OutputTimes, IntervalsThatAreNotBinaryFractionsGiveOneOutputPerInterval) {
  // 50 * 2e-6 = 9.999999999999999e-05 and 10 * 1e-6 = 9.999999999999999e-06 fall short of the
  // end time: they are the output at the end, not one an ulp before it.
  struct Case {
    double interval, t_end;
    size_t outputs;
  };
  for (const Case c : {Case{2e-6, 1e-4, 51}, Case{1e-6, 1e-5, 11}, Case{3e-6, 2.1e-5, 8},
                       Case{0.1, 1.0, 11}, Case{1e-3, 60e-3, 61}, Case{4e-6, 1e-5, 4}}) {
    const std::vector<double> stops = Stops(c.interval, c.t_end, 1e-3 * 1e-7);
    EXPECT_EQ(stops.size(), c.outputs) << c.interval << " to " << c.t_end;
    EXPECT_EQ(stops.back(), c.t_end);
    for (size_t k = 1; k + 1 < stops.size(); ++k) EXPECT_EQ(stops[k], k * c.interval);
  }
}

TEST(OutputTimes, AnEndBetweenOutputsIsTheLastStop) {
  const std::vector<double> stops = Stops(4e-6, 1e-5, 1e-10);
  ASSERT_EQ(stops.size(), 4u);
  EXPECT_EQ(stops[2], 8e-6);
  EXPECT_EQ(stops[3], 1e-5);
}

// The shear case's event is due at 0.265e-3 s, its outputs at k * 5e-6, and 53 * 5e-6 is
// 2.6500000000000004e-4: the event once got a stop of its own, 4e-20 s before the output.
TEST(OutputTimes, AnEventAnUlpFromAnOutputTakesNoStepOfItsOwn) {
  Params p = LoadCase(test::CasePath("wetting")).params;
  ShearEvent e;
  e.time = 1e-5;  // 10 * 1e-6 is 9.999999999999999e-06
  e.phase = 1 - p.main_phase;
  e.peak_speed = 0.1;
  e.height = p.domain_max.y() - p.domain_min.y();
  p.events.push_back(e);
  const double t_end = 1.2e-5;
  Solver solver(p);
  const OutputTimes outputs(1e-6, t_end, kStopTolerance * solver.limits().Min());
  double smallest = 1;
  while (solver.state().time < t_end) {
    ASSERT_FALSE(solver.Step(outputs.NextAfter(solver.state().time)));
    smallest = std::min(smallest, solver.last_dt());
  }
  // Steps are ~1e-7 s; the rounding step was ~1e-20 s.
  EXPECT_GT(smallest, 1e-15);
  // The event happened: the water moves.
  double vmax = 0;
  for (int i = 0; i < solver.state().n_fluid; ++i)
    if (solver.state().phase[i] == e.phase)
      vmax = std::max(vmax, std::abs(solver.state().vel[i].x()));
  EXPECT_GT(vmax, 0.01);
}

}  // namespace
}  // namespace droplab
