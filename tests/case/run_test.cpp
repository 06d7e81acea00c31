// `droplab run`: the same bytes on 1 and 2 threads, a restart that continues, a blow-up that
// stops with its time and step and leaves valid files, an equilibrium that says which rows it
// could not use.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/case/outputs.h"
#include "app/case/run_case.h"
#include "engine/simd.h"
#include "engine/solver.h"
#include "support/capture.h"
#include "support/test_paths.h"

namespace droplab {
namespace {

namespace fs = std::filesystem;
using test::Slurp;

fs::path Fresh(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("droplab_run_" + name);
  fs::remove_all(d);
  return d;
}

int RunWetting(const std::string& out, int threads, std::vector<std::string> sets,
               std::string restart = "") {
  RunOptions opt;
  opt.case_path = test::CasePath("wetting");
  opt.overrides = std::move(sets);
  opt.out_dir = out;
  opt.threads = threads;
  opt.restart = std::move(restart);
  opt.progress = false;
  return RunCase(opt);
}

TEST(Run, OneAndTwoThreadsWriteTheSameBytes) {
  const fs::path a = Fresh("t1"), b = Fresh("t2");
  const std::vector<std::string> sets = {"time.end=30e-6", "time.output_interval=2e-6"};
  ASSERT_EQ(RunWetting(a.string(), 1, sets), 0);
  ASSERT_EQ(RunWetting(b.string(), 2, sets), 0);
  const std::string sa = Slurp(a / "series.csv");
  EXPECT_GT(std::count(sa.begin(), sa.end(), '\n'), 15);
  EXPECT_EQ(sa, Slurp(b / "series.csv"));
  EXPECT_EQ(Slurp(a / "state.csv"), Slurp(b / "state.csv"));
}

// The solver's vector loops on the baseline x86-64 instructions and on AVX2 (engine/simd.h):
// the same bytes, or results would depend on the machine.
TEST(Run, EveryInstructionSetWritesTheSameBytes) {
  if (!CpuHasAvx2()) GTEST_SKIP() << "this CPU has no AVX2: one path only";
  const fs::path a = Fresh("baseline"), b = Fresh("avx2");
  const std::vector<std::string> sets = {"time.end=30e-6", "time.output_interval=2e-6",
                                         "surface.contact_model=force"};
  const SimdPath was = ActiveSimdPath();
  SetSimdPath(SimdPath::kBaseline);
  ASSERT_EQ(RunWetting(a.string(), 2, sets), 0);
  SetSimdPath(SimdPath::kAvx2);
  ASSERT_EQ(RunWetting(b.string(), 2, sets), 0);
  SetSimdPath(was);
  EXPECT_NE(Slurp(a / "summary.json").find("\"simd\": \"baseline\""), std::string::npos);
  EXPECT_NE(Slurp(b / "summary.json").find("\"simd\": \"avx2\""), std::string::npos);
  EXPECT_EQ(Slurp(a / "series.csv"), Slurp(b / "series.csv"));
  EXPECT_EQ(Slurp(a / "state.csv"), Slurp(b / "state.csv"));
}

// Row k is at k * time.output_interval, however the interval rounds in binary.
TEST(Run, OneRowPerOutputIntervalAtExactlyKTimesIt) {
  const fs::path out = Fresh("rows");
  ASSERT_EQ(RunWetting(out.string(), 2, {"time.end=1e-5", "time.output_interval=1e-6"}), 0);
  std::istringstream in(Slurp(out / "series.csv"));
  std::string line;
  std::getline(in, line);  // header
  std::vector<double> t;
  while (std::getline(in, line)) t.push_back(std::stod(line.substr(0, line.find(','))));
  ASSERT_EQ(t.size(), 11u);
  for (size_t k = 0; k < t.size(); ++k) EXPECT_NEAR(t[k], k * 1e-6, 1e-18) << "row " << k;
}

TEST(Run, RestartContinuesBitForBit) {
  const fs::path whole = Fresh("whole"), first = Fresh("first"), second = Fresh("second");
  ASSERT_EQ(RunWetting(whole.string(), 2, {"time.end=20e-6", "time.output_interval=10e-6"}), 0);
  ASSERT_EQ(RunWetting(first.string(), 2, {"time.end=10e-6", "time.output_interval=10e-6"}), 0);
  ASSERT_EQ(RunWetting(second.string(), 2, {"time.end=20e-6", "time.output_interval=10e-6"},
                       (first / "state.csv").string()),
            0);
  EXPECT_EQ(Slurp(whole / "state.csv"), Slurp(second / "state.csv"));
  // Three comment lines and the wall particles' stored angles (the contact-line force's, one
  // "# wall_angle" line each), then the header and one row a particle.
  std::istringstream state(Slurp(whole / "state.csv"));
  int comments = 0, rows = 0;
  for (std::string line; std::getline(state, line);) ++(line.starts_with("#") ? comments : rows);
  EXPECT_GE(comments, 3);
  EXPECT_EQ(rows, 1 + 5100);
}

// The contact lines read the last step's curvature and their wall particles keep the last
// step's angles: state.csv carries both, so a restart under a window or the contact-line force
// continues bit for bit too. The window's lines pin in the first microseconds of the wetting
// start and the force model's lines move, so both paths are exercised.
TEST(Run, RestartWithContactLinesContinuesBitForBit) {
  for (const std::vector<std::string>& model :
       {std::vector<std::string>{"surface.advancing_angle=70", "surface.receding_angle=50"},
        std::vector<std::string>{"surface.contact_model=force", "surface.line_friction=0.3"}}) {
    const fs::path whole = Fresh("lines_whole"), first = Fresh("lines_first"),
                   second = Fresh("lines_second");
    auto sets = [&](const char* end) {
      std::vector<std::string> v = model;
      v.push_back(std::string("time.end=") + end);
      v.push_back("time.output_interval=10e-6");
      return v;
    };
    ASSERT_EQ(RunWetting(whole.string(), 2, sets("20e-6")), 0);
    ASSERT_EQ(RunWetting(first.string(), 2, sets("10e-6")), 0);
    ASSERT_EQ(RunWetting(second.string(), 2, sets("20e-6"), (first / "state.csv").string()), 0);
    const std::string state = Slurp(first / "state.csv");
    EXPECT_NE(state.find("\n# wall_angle "), std::string::npos) << model[0];
    EXPECT_EQ(Slurp(whole / "state.csv"), Slurp(second / "state.csv")) << model[0];
  }
}

// The transport velocity's push (engine/transport_velocity.h) is summed from the pairs at the
// step's start, which a restart rebuilds from state.csv: the same bytes whole and restarted, on 1
// and 2 threads.
TEST(Run, TransportVelocityRestartsBitForBitOnAnyThreadCount) {
  const fs::path whole = Fresh("tv_whole"), one = Fresh("tv_one"), first = Fresh("tv_first"),
                 second = Fresh("tv_second");
  auto sets = [](const char* end) {
    return std::vector<std::string>{"surface.contact_model=force", "eos.transport_pressure=5000",
                                    std::string("time.end=") + end, "time.output_interval=10e-6"};
  };
  ASSERT_EQ(RunWetting(whole.string(), 2, sets("20e-6")), 0);
  ASSERT_EQ(RunWetting(one.string(), 1, sets("20e-6")), 0);
  ASSERT_EQ(RunWetting(first.string(), 2, sets("10e-6")), 0);
  ASSERT_EQ(RunWetting(second.string(), 2, sets("20e-6"), (first / "state.csv").string()), 0);
  EXPECT_EQ(Slurp(whole / "state.csv"), Slurp(one / "state.csv"));
  EXPECT_EQ(Slurp(whole / "state.csv"), Slurp(second / "state.csv"));
  // And the push moves the particles: not the run without it.
  const fs::path plain = Fresh("tv_plain");
  ASSERT_EQ(
      RunWetting(plain.string(), 2,
                 {"surface.contact_model=force", "time.end=20e-6", "time.output_interval=10e-6"}),
      0);
  EXPECT_NE(Slurp(whole / "state.csv"), Slurp(plain / "state.csv"));
}

TEST(Run, BlowUpStopsWithTimeAndStepAndLeavesValidFiles) {
  // c0 = 2 m/s is far too soft for the wetting start: the density error passes 10 %.
  const fs::path out = Fresh("blowup");
  const test::Captured r = test::Capture([&] {
    return RunWetting(out.string(), 2,
                      {"eos.sound_speed=2", "time.end=0.1e-3", "time.output_interval=1e-6"});
  });
  const std::string& err = r.err;
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(err.find("blew up"), std::string::npos) << err;
  EXPECT_NE(err.find("at t = "), std::string::npos) << err;
  EXPECT_NE(err.find(", step "), std::string::npos) << err;
  const std::string summary = Slurp(out / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"blew_up\""), std::string::npos);
  const std::string series = Slurp(out / "series.csv");
  ASSERT_FALSE(series.empty());
  EXPECT_EQ(series.back(), '\n');  // every row complete
  EXPECT_FALSE(fs::exists(out / "state.csv"));
}

TEST(Run, ProfileGivesEveryStageItsSecondsAndTheyAddUpToTheWallTime) {
  const fs::path out = Fresh("profile");
  RunOptions opt;
  opt.case_path = test::CasePath("wetting");
  opt.overrides = {"time.end=4e-6", "time.output_interval=2e-6"};
  opt.out_dir = out.string();
  opt.progress = false;
  opt.profile = true;
  RunSummary summary;
  const test::Captured r = test::Capture([&] { return RunCase(opt, &summary); });
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_EQ(summary.profile.size(), static_cast<size_t>(kStageCount) + 1);
  double total = 0;
  for (int k = 0; k < kStageCount; ++k) {
    EXPECT_EQ(summary.profile[k].first, kStageNames[k]);
    EXPECT_GE(summary.profile[k].second, 0);
    EXPECT_NE(r.err.find(kStageNames[k]), std::string::npos) << r.err;
    total += summary.profile[k].second;
  }
  EXPECT_GT(summary.profile[kStageNeighbours].second, 0);
  // Every stage is timed inside the run's wall time, and the rest is outside the solver.
  EXPECT_LE(total, summary.wall_time);
  EXPECT_NEAR(summary.profile.back().second, summary.wall_time - total, 1e-12);
  const std::string json = Slurp(out / "summary.json");
  EXPECT_NE(json.find("\"profile_seconds\": {"), std::string::npos) << json;
  EXPECT_NE(json.find("\"outside the solver\": "), std::string::npos) << json;
  // Without --profile there is none.
  opt.profile = false;
  ASSERT_EQ(RunCase(opt), 0);
  EXPECT_EQ(Slurp(out / "summary.json").find("profile_seconds"), std::string::npos);
}

TEST(Run, EquilibriumLeavesOutAndCountsUndefinedRows) {
  Series series;
  const double nan = std::nan("");
  const double rise[] = {9.0, 1.0, nan, 3.0, nan};  // the first row is before the window
  for (int r = 0; r < 5; ++r) {
    series.t.push_back(r);
    series.rows.push_back({{"rise_left", "level_centre"}, {rise[r], 2.0}});
  }
  const Series::Window w = series.MeanFrom(1.0);
  EXPECT_EQ(w.rows, 4);
  EXPECT_DOUBLE_EQ(w.mean.Get("rise_left"), 2.0);
  EXPECT_DOUBLE_EQ(w.mean.Get("level_centre"), 2.0);
  ASSERT_EQ(w.undefined.names.size(), 1u);
  EXPECT_EQ(w.undefined.names[0], "rise_left");
  EXPECT_EQ(w.undefined.values[0], 2.0);

  RunSummary s;
  s.equilibrium = w;
  const fs::path out = Fresh("undefined");
  fs::create_directories(out);
  WriteSummary((out / "summary.json").string(), s);
  const std::string json = Slurp(out / "summary.json");
  EXPECT_NE(json.find("\"rows\": 4"), std::string::npos) << json;
  EXPECT_NE(json.find("\"equilibrium_undefined_rows\": {\n    \"rise_left\": 2\n  }"),
            std::string::npos)
      << json;
}

}  // namespace
}  // namespace droplab
