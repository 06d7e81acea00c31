// Golden frames: each session under tests/golden/ is run again and its stills compared with the
// PNGs in tests/golden/frames/. The tolerance and the measurements behind it are in
// tests/golden/README.md; scripts/update-goldens.sh makes the frames anew on purpose.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <set>

#include "app/cli/command_line.h"
#include "golden/tolerance.h"
#include "video/image_compare.h"

namespace droplab {
namespace {

namespace fs = std::filesystem;

constexpr int kMaxChannel = test::kGoldenMaxChannel;
constexpr double kMaxFraction = test::kGoldenMaxFraction;

fs::path SourceDir() {
  const char* dir = std::getenv("DROPLAB_SOURCE_DIR");
  return fs::path(dir ? dir : ".");
}

// Runs tests/golden/NAME.session (case paths are relative to the source tree) into a fresh
// folder; extra arguments go to the session command.
fs::path RunGoldenSession(const std::string& name, const std::string& tag,
                          std::vector<std::string> extra = {}) {
  const fs::path out = fs::temp_directory_path() / ("droplab_golden_" + tag);
  fs::remove_all(out);
  const fs::path here = fs::current_path();
  fs::current_path(SourceDir());
  std::vector<std::string> args = {"droplab", "session", "tests/golden/" + name + ".session",
                                   "--out", out.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  const int code = Main(static_cast<int>(argv.size()), argv.data());
  fs::current_path(here);
  EXPECT_EQ(code, 0) << name << ".session failed";
  return out;
}

std::set<std::string> Frames(const fs::path& dir, const std::string& prefix) {
  std::set<std::string> names;
  if (!fs::is_directory(dir)) return names;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (e.path().extension() == ".png" && n.rfind(prefix, 0) == 0) names.insert(n);
  }
  return names;
}

Comparison CompareWithGolden(const fs::path& actual_png, const std::string& name) {
  Image expected, actual;
  std::string error;
  EXPECT_TRUE(ReadPng((SourceDir() / "tests/golden/frames" / name).string(), expected, &error))
      << error;
  EXPECT_TRUE(ReadPng(actual_png.string(), actual, &error)) << error;
  if (expected.width != actual.width || expected.height != actual.height) {
    ADD_FAILURE() << name << ": size " << actual.width << "x" << actual.height << ", golden "
                  << expected.width << "x" << expected.height;
    Comparison all;
    all.fraction = 1;
    return all;
  }
  return CompareImages(expected, actual, kMaxChannel);
}

void CheckCase(const std::string& name) {
  const fs::path out = RunGoldenSession(name, name);
  const std::set<std::string> golden = Frames(SourceDir() / "tests/golden/frames", name + "_");
  ASSERT_FALSE(golden.empty()) << "no golden frames for " << name;
  EXPECT_EQ(Frames(out, name + "_"), golden) << "the session made other frames than the goldens";
  for (const std::string& f : golden) {
    if (!fs::exists(out / f)) continue;
    const Comparison c = CompareWithGolden(out / f, f);
    EXPECT_LE(c.fraction, kMaxFraction)
        << f << ": " << c.differing << " pixels differ (largest channel difference "
        << c.max_channel << "); see where with: droplab compare tests/golden/frames/" << f << " "
        << (out / f).string() << " --diff diff.png";
  }
}

TEST(Golden, Wetting) { CheckCase("wetting"); }
TEST(Golden, Tank) { CheckCase("tank"); }
TEST(Golden, Shear) { CheckCase("shear"); }
TEST(Golden, Smooth) { CheckCase("smooth"); }  // the smooth style (smooth_style.h)

// A small change of physics must show: the wetting drop at 61 degrees instead of 60 differs
// from the golden frame at 0.265 ms beyond the tolerance.
TEST(Golden, CatchAContactAngleOneDegreeOff) {
  const fs::path out =
      RunGoldenSession("wetting", "wetting_61", {"--set", "surface.contact_angle=61"});
  const Comparison c =
      CompareWithGolden(out / "wetting_0.265ms_phase.png", "wetting_0.265ms_phase.png");
  EXPECT_GT(c.fraction, kMaxFraction);
  std::printf(
      "61 instead of 60 degrees: %lld pixels (%.2f %%) differ, largest channel difference %d\n",
      c.differing, 100 * c.fraction, c.max_channel);
}

}  // namespace
}  // namespace droplab
