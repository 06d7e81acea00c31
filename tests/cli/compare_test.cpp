// droplab compare and the image comparison under it: zero for identical frames; a particle
// moved by one diameter, a phase colour changed and a frame one pixel narrower are caught; the
// diff image marks exactly the changed pixels; folders are compared name by name.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/cli/command_line.h"
#include "golden/tolerance.h"
#include "render/colour_maps.h"
#include "render/frame_renderer.h"
#include "support/capture.h"
#include "support/grid_snapshot.h"
#include "support/test_paths.h"
#include "video/image_compare.h"
#include "video/png_writer.h"

namespace droplab {
namespace {

namespace fs = std::filesystem;
using test::Slurp;

// Particles of diameter dx = 1 every 2 units, oil in a disc, water around: moving one by a
// diameter puts it where there was background.
Snapshot Sparse() {
  return test::GridSnapshot(
      24, 12, 2.0, [](const Vec2& p) { return (p - Vec2(24, 12)).norm() < 7 ? 1 : 0; }, false);
}

Image Render(const Snapshot& s) {
  std::string error;
  auto r = FrameRenderer::Create(480, 240, &error);
  EXPECT_TRUE(r) << error;
  View v;
  v.width = 480;
  v.height = 240;
  const Frame f = r->Render(s, v);
  return {f.width, f.height, f.rgba};
}

fs::path Folder(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("droplab_compare_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string Write(const fs::path& dir, const std::string& name, const Image& im) {
  const std::string p = (dir / name).string();
  EXPECT_TRUE(WritePng(p, im.width, im.height, im.rgba));
  return p;
}

struct Outcome {
  int code;
  std::string out, err;
};

Outcome Compare(std::vector<std::string> args) {
  args.insert(args.begin(), {"droplab", "compare"});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  const test::Captured c =
      test::Capture([&] { return Main(static_cast<int>(argv.size()), argv.data()); });
  return {c.code, c.out, c.err};
}

const std::string kChannel = std::to_string(test::kGoldenMaxChannel);
const std::string kFraction = std::to_string(test::kGoldenMaxFraction);

TEST(Compare, IdenticalFramesShowNoDifference) {
  const fs::path d = Folder("same");
  const Image im = Render(Sparse());
  const Outcome r = Compare({Write(d, "a.png", im), Write(d, "b.png", im)});
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("size 480x240, largest channel difference 0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(": 0 (0 % of 115200), PSNR inf: within tolerance"), std::string::npos)
      << r.out;
}

TEST(Compare, OneParticleMovedByOneDiameterIsCaught) {
  const fs::path d = Folder("moved");
  Snapshot s = Sparse();
  const Image before = Render(s);
  s.pos[5].x() += s.dx;
  const Image after = Render(s);
  const Comparison c = CompareImages(before, after, test::kGoldenMaxChannel);
  EXPECT_GT(c.fraction, test::kGoldenMaxFraction);
  EXPECT_GT(c.differing, 20);  // the disc left one place and arrived at another, about 5 px across
  const Outcome r =
      Compare({Write(d, "a.png", before), Write(d, "b.png", after), "--max-channel", kChannel,
               "--max-fraction", kFraction, "--diff", (d / "diff.png").string()});
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("DIFFERS beyond tolerance"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(d / "diff.png"));
}

TEST(Compare, APhaseColourChangedIsCaught) {
  const fs::path d = Folder("colour");
  const Image before = Render(Sparse());
  Image after = before;
  // The oil's colour a little greener, as a changed palette would make it.
  const Rgb oil = PhaseColour(1);
  long long changed = 0;
  for (size_t p = 0; p < after.rgba.size(); p += 4)
    if (after.rgba[p] == oil[0] && after.rgba[p + 1] == oil[1] && after.rgba[p + 2] == oil[2]) {
      after.rgba[p + 1] += 6;
      ++changed;
    }
  ASSERT_GT(changed, 100);
  const Comparison c = CompareImages(before, after, test::kGoldenMaxChannel);
  EXPECT_EQ(c.max_channel, 6);
  EXPECT_EQ(c.differing, changed);
  EXPECT_EQ(Compare({Write(d, "a.png", before), Write(d, "b.png", after), "--max-channel", kChannel,
                     "--max-fraction", kFraction})
                .code,
            1);
}

TEST(Compare, UnusableInputExitsTwo) {
  const fs::path d = Folder("unusable");
  const Image im = Render(Sparse());
  Image narrow;
  narrow.width = im.width - 1;
  narrow.height = im.height;
  for (int y = 0; y < im.height; ++y)
    narrow.rgba.insert(narrow.rgba.end(), im.rgba.begin() + 4 * y * im.width,
                       im.rgba.begin() + 4 * (y * im.width + narrow.width));
  const std::string a = Write(d, "a.png", im), b = Write(d, "narrow.png", narrow);
  Outcome r = Compare({a, b});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("sizes differ: " + a + " is 480x240, " + b + " is 479x240"),
            std::string::npos)
      << r.err;
  std::ofstream(d / "text.png") << "not an image";
  r = Compare({a, (d / "text.png").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("text.png: not a PNG"), std::string::npos) << r.err;
  // A chunk that claims more bytes than the file has (stb_image would allocate what it claims)
  // and a header that claims more than 8192 x 8192 pixels.
  std::string png = Slurp(a);
  png.replace(33, 4, std::string("\x7f\xff\xff\xf0", 4));  // the length of the chunk after IHDR
  std::ofstream(d / "long_chunk.png", std::ios::binary) << png;
  r = Compare({a, (d / "long_chunk.png").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("long_chunk.png: broken PNG (a chunk is longer than the file)"),
            std::string::npos)
      << r.err;
  png = Slurp(a);
  png.replace(16, 8, std::string("\x00\x00\x27\x10\x00\x00\x27\x10", 8));  // 10000 x 10000
  std::ofstream(d / "huge.png", std::ios::binary) << png;
  r = Compare({a, (d / "huge.png").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("huge.png: 10000x10000 is larger than the 67108864 pixels read"),
            std::string::npos)
      << r.err;
  r = Compare({a, (d / "absent.png").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("absent.png: cannot open"), std::string::npos) << r.err;
  r = Compare({a, a, "--max-channel", "300"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--max-channel: expected a whole number from 0 to 255, got 300"),
            std::string::npos);
}

TEST(Compare, TheDiffMarksExactlyThePlantedPixels) {
  const Image before = Render(Sparse());
  Image after = before;
  std::vector<bool> planted(before.rgba.size() / 4, false);
  const auto plant = [&](int x, int y) {
    const size_t p = static_cast<size_t>(y) * after.width + x;
    after.rgba[4 * p] ^= 0x80;
    planted[p] = true;
  };
  for (int y = 100; y < 104; ++y)
    for (int x = 200; x < 205; ++x) plant(x, y);
  plant(0, 0);
  plant(479, 239);
  plant(17, 201);
  const Image diff = DiffImage(before, after, 0);
  ASSERT_EQ(diff.rgba.size(), after.rgba.size());
  for (size_t p = 0; p < planted.size(); ++p) {
    const bool magenta =
        diff.rgba[4 * p] == 255 && diff.rgba[4 * p + 1] == 0 && diff.rgba[4 * p + 2] == 255;
    ASSERT_EQ(magenta, planted[p]) << "pixel " << p % 480 << "," << p / 480;
  }
}

TEST(Compare, FoldersNameByNameWithMissingAndExtraFrames) {
  const fs::path a = Folder("dir_a"), b = Folder("dir_b"), diffs = Folder("dir_diff");
  Snapshot s = Sparse();
  const Image one = Render(s);
  s.pos[40].y() += 1;
  const Image moved = Render(s);
  Write(a, "same.png", one);
  Write(b, "same.png", one);
  Write(a, "moved.png", one);
  Write(b, "moved.png", moved);
  Write(a, "gone.png", one);
  Write(b, "new.png", one);
  Outcome r = Compare({a.string(), b.string(), "--diff", diffs.string()});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("same.png: size 480x240, largest channel difference 0"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("moved.png: size 480x240"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("gone.png: missing from " + b.string()), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("new.png: extra in " + b.string()), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("2 frames compared: 1 differ, 1 missing, 1 extra"), std::string::npos)
      << r.out;
  EXPECT_TRUE(fs::exists(diffs / "moved.png"));
  EXPECT_FALSE(fs::exists(diffs / "same.png"));
  EXPECT_TRUE(fs::exists(diffs / "summary.txt"));
  fs::remove(a / "gone.png");
  fs::remove(b / "new.png");
  fs::remove(a / "moved.png");
  fs::remove(b / "moved.png");
  r = Compare({a.string(), b.string()});
  EXPECT_EQ(r.code, 0) << r.out;
}

}  // namespace
}  // namespace droplab
