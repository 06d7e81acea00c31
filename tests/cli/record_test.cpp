// droplab record: bad input refused before the simulation, and the same recording twice gives
// the same bytes (Ctrl-C: interrupt_test.cpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/cli/command_line.h"
#include "support/capture.h"
#include "support/movie_frames.h"
#include "support/test_paths.h"

namespace droplab {
namespace {

namespace fs = std::filesystem;
using test::Slurp;

int Record(std::vector<std::string> args) {
  args.insert(args.begin(), {"droplab", "record", test::CasePath("wetting")});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return Main(static_cast<int>(argv.size()), argv.data());
}

struct Bad {
  const char* name;
  std::vector<std::string> args;
  const char* expected;
};

class RecordBadInput : public ::testing::TestWithParam<Bad> {};
void PrintTo(const Bad& b, std::ostream* os) { *os << b.name; }

TEST_P(RecordBadInput, IsRefusedBeforeTheSimulationStarts) {
  const fs::path out = fs::temp_directory_path() / "droplab_record_bad";
  fs::remove_all(out);
  std::vector<std::string> args = GetParam().args;
  for (std::string& a : args)
    if (a == "OUT") a = (out / "movie.mp4").string();
  const test::Captured r = test::Capture([&] { return Record(args); });
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find(GetParam().expected), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "movie.mp4"));
}

INSTANTIATE_TEST_SUITE_P(
    Kinds, RecordBadInput,
    ::testing::Values(
        Bad{"mode", {"--mode", "rainbow", "--mp4", "OUT"}, "--mode: expected one of phase, normal"},
        Bad{"overlay",
            {"--overlay", "interface,glitter", "--mp4", "OUT"},
            "unknown overlay 'glitter'"},
        Bad{"size_zero", {"--size", "0x720", "--mp4", "OUT"}, "1 to 8192"},
        Bad{"size_huge", {"--size", "9000x720", "--mp4", "OUT"}, "1 to 8192"},
        Bad{"zoom_outside",
            {"--zoom", "0,0,1,1", "--mp4", "OUT"},
            "--zoom: the rectangle must lie inside"},
        Bad{"frame_dt_below_the_step",
            {"--frame-dt", "1e-12", "--mp4", "OUT"},
            "--frame-dt: 1e-12 s is shorter than the first time step"},
        Bad{"unwritable",
            {"--mp4", "/proc/droplab/movie.mp4"},
            "--mp4: cannot write to the folder"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Record, SameRecordingTwiceGivesTheSameBytes) {
  const fs::path a = fs::temp_directory_path() / "droplab_rec_a",
                 b = fs::temp_directory_path() / "droplab_rec_b";
  for (const fs::path& d : {a, b}) {
    fs::remove_all(d);
    ASSERT_EQ(Record({"--set", "time.end=20e-6", "--frame-dt", "5e-6", "--size", "320x180", "--png",
                      (d / "png").string(), "--mp4", (d / "m.mp4").string()}),
              0);
  }
  for (int k = 0; k < 5; ++k) {
    const std::string name = "png/frame_00000" + std::to_string(k) + ".png";
    ASSERT_TRUE(fs::exists(a / name)) << name;
    EXPECT_EQ(Slurp(a / name), Slurp(b / name)) << name;
  }
  EXPECT_FALSE(fs::exists(a / "png/frame_000005.png"));
  EXPECT_EQ(Slurp(a / "m.mp4"), Slurp(b / "m.mp4"));
  EXPECT_EQ(test::DecodedFrames((a / "m.mp4").string()), 5);
}

// Frame k is at k * frame_dt: 10 * 1e-6 is 9.999999999999999e-06 in binary, which once made an
// eleventh frame and then a twelfth at time.end, the same picture.
TEST(Record, FramesAtIntervalsThatAreNotBinaryFractions) {
  const fs::path d = fs::temp_directory_path() / "droplab_rec_frames";
  fs::remove_all(d);
  ASSERT_EQ(Record({"--set", "time.end=1e-5", "--frame-dt", "1e-6", "--size", "160x90", "--png",
                    d.string()}),
            0);
  int n = 0;
  for (const auto& e : fs::directory_iterator(d)) n += e.path().extension() == ".png";
  EXPECT_EQ(n, 11);
  EXPECT_NE(Slurp(d / "frame_000009.png"), Slurp(d / "frame_000010.png"));
}

}  // namespace
}  // namespace droplab
