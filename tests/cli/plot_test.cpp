// droplab plot: columns of CSV files drawn as a line chart to a PNG of the asked size, the
// curves in their colours; unreadable input refused with the file, line or column named.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "app/cli/command_line.h"
#include "support/capture.h"
#include "video/png_image.h"

namespace droplab {
namespace {

namespace fs = std::filesystem;

fs::path Folder() {
  const fs::path d = fs::temp_directory_path() / "droplab_plot_test";
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

int RunPlot(std::vector<std::string> args) {
  args.insert(args.begin(), {"droplab", "plot"});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return Main(static_cast<int>(argv.size()), argv.data());
}

// Pixels within 40 of (r, g, b) in every channel.
int CountNear(const Image& im, int r, int g, int b) {
  int n = 0;
  for (size_t k = 0; k + 3 < im.rgba.size(); k += 4)
    n += std::abs(im.rgba[k] - r) < 40 && std::abs(im.rgba[k + 1] - g) < 40 &&
         std::abs(im.rgba[k + 2] - b) < 40;
  return n;
}

TEST(Plot, DrawsTheCurvesInTheirColours) {
  const fs::path d = Folder();
  std::ofstream(d / "a.csv") << "t,length,other\n0,1,5\n1,2,5\n2,nan,5\n3,3,5\n";
  const std::string out = (d / "chart.png").string();
  ASSERT_EQ(RunPlot({out, "--curve", "a=" + (d / "a.csv").string() + ":t:length", "--dashed",
                 "b=" + (d / "a.csv").string() + ":t:other", "--size", "400x300", "--title",
                 "T"}),
            0);
  Image im;
  std::string error;
  ASSERT_TRUE(ReadPng(out, im, &error)) << error;
  EXPECT_EQ(im.width, 400);
  EXPECT_EQ(im.height, 300);
  // Okabe-Ito blue (0, 114, 178): the first solid curve and its dashed twin.
  EXPECT_GT(CountNear(im, 0, 114, 178), 200);
}

TEST(Plot, RefusesWhatItCannotRead) {
  const fs::path d = Folder();
  std::ofstream(d / "a.csv") << "t,length\n0,1\n1,x\n";
  const std::string out = (d / "chart.png").string(), a = (d / "a.csv").string();
  const struct {
    std::vector<std::string> args;
    std::string says;
  } cases[] = {
      {{out, "--curve", "a=" + d.string() + "/none.csv:t:length"}, "none.csv: cannot open"},
      {{out, "--curve", "a=" + a + ":t:height"}, "no column named height"},
      {{out, "--curve", "a=" + a + ":t:length"}, "a.csv:3: column length is not a number"},
      {{out, "--curve", "no-colons"}, "expected LABEL=FILE:XCOL:YCOL"},
      {{out}, "nothing to plot"},
      {{out, "--curve", "a=" + a + ":t:t", "--size", "10x10"}, "--size 10x10"},
  };
  for (const auto& c : cases) {
    const test::Captured r = test::Capture([&] { return RunPlot(c.args); });
    EXPECT_EQ(r.code, 1) << c.says;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(out));
}

// A sweep's folder (a real one of three short wetting runs, kept under tests/cli/) drawn as one
// figure: the same pixels as its golden (tests/golden/plots, made by scripts/update-goldens.sh),
// with the measured curve and its dots in blue inside the axes.
TEST(Plot, DrawsASweepAsItsGolden) {
  const std::string source = std::getenv("DROPLAB_SOURCE_DIR");
  const fs::path d = Folder();
  const std::string out = (d / "sweep.png").string();
  ASSERT_EQ(RunPlot({source + "/tests/cli/sweep_fixture", "--x", "surface.contact_angle", "--y",
                     "contact_length", "--out", out, "--size", "640x360"}),
            0);
  Image im, golden;
  std::string error;
  ASSERT_TRUE(ReadPng(out, im, &error)) << error;
  ASSERT_TRUE(ReadPng(source + "/tests/golden/plots/sweep_contact_length.png", golden, &error))
      << error;
  EXPECT_EQ(im.width, 640);
  EXPECT_EQ(im.height, 360);
  EXPECT_GT(CountNear(im, 0, 114, 178), 500);  // the curves and their dots, not a blank frame
  EXPECT_TRUE(im.rgba == golden.rgba)
      << "differs from its golden: droplab compare " << source
      << "/tests/golden/plots/sweep_contact_length.png " << out << " --diff diff.png";
}

TEST(Plot, RefusesWhatASweepCannotGive) {
  const std::string source = std::getenv("DROPLAB_SOURCE_DIR");
  const std::string sweep = source + "/tests/cli/sweep_fixture";
  const fs::path d = Folder();
  const struct {
    std::vector<std::string> args;
    std::string says;
  } cases[] = {
      {{sweep, "--x", "surface.sigma"}, "not a swept key"},
      {{sweep, "--y", "no_such"}, "--y no_such: no such quantity"},
      {{sweep, "--out", (d / "one.png").string()},
       "--out names one figure, and these options make 8"},
      {{sweep, "--curve", "a=b:c:d"}, "--curve and --dashed are for a PNG"},
      {{d.string()}, "not a sweep's folder"},
      {{(d / "chart.png").string(), "--x", "t"}, "--x, --y and --out are for a sweep's folder"},
  };
  for (const auto& c : cases) {
    const test::Captured r = test::Capture([&] { return RunPlot(c.args); });
    EXPECT_EQ(r.code, 1) << c.says;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace droplab
