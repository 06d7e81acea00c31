// Scripted sessions drive the panels through ImGui input: a slider reaches the engine, Pause and
// Step do what they say, screenshots show the panels (or not), the same script gives the same
// frames, and a bad script fails with its line and still leaves a playable movie.
#include "app/interactive/session.h"

#include <gtest/gtest.h>
#include <imgui.h>
#include <stb_image.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "support/capture.h"
#include "support/movie_frames.h"
#include "support/test_paths.h"

namespace droplab {
namespace {

namespace fs = std::filesystem;
using test::Slurp;

struct Result {
  int code;
  std::string err;
};

// Runs `script` (CASE stands for the wetting case's path) with output in `out`.
Result RunScript(const std::string& name, std::string script, const fs::path& out,
                 const std::string& size = "1280x720") {
  for (size_t at; (at = script.find("CASE")) != std::string::npos;)
    script.replace(at, 4, test::CasePath("wetting"));
  const fs::path file = fs::temp_directory_path() / (name + ".session");
  std::ofstream(file) << script;
  fs::remove_all(out);
  SessionOptions options;
  options.script = file.string();
  options.out = out.string();
  std::sscanf(size.c_str(), "%dx%d", &options.width, &options.height);
  const test::Captured c = test::Capture([&] { return RunSession(options); });
  return {c.code, c.err};
}

std::vector<unsigned char> Pixels(const fs::path& png) {
  int w, h, n;
  unsigned char* data = stbi_load(png.c_str(), &w, &h, &n, 4);
  std::vector<unsigned char> px(data, data + (data ? w * h * 4 : 0));
  stbi_image_free(data);
  return px;
}

TEST(Session, SliderReachesTheEngineAndTheDropPullsBack) {
  const Result r = RunScript("slider", R"(
load CASE time.output_interval=2e-5
set "Damping" 10000
expect damping.rate == 10000
click "Play"
wait t=0.2e-3
expect surface.contact_angle == 60
expect walls.bottom.contact_angle == 60
expect contact_length > 0.2e-3
drag "Contact angle" 120
expect surface.contact_angle == 120
expect walls.left.contact_angle == 120
expect "Contact angle" == 120
wait t=0.4e-3
expect contact_length < 0.17e-3
)",
                             fs::temp_directory_path() / "droplab_session_slider");
  EXPECT_EQ(r.code, 0) << r.err;
}

TEST(Session, PauseStopsTimeAndStepTakesOneStep) {
  // A short frame interval (a few steps a frame) keeps the ThreadSanitizer run of this short.
  const Result r = RunScript("pause", R"(
load CASE time.output_interval=1e-6
expect step == 0
click "Step"
expect step == 1
click "Play"
wait frames=3
click "Pause"
mark
wait frames=4
expect time == mark
expect step == mark
click "Step"
expect time > mark
)",
                             fs::temp_directory_path() / "droplab_session_pause");
  EXPECT_EQ(r.code, 0) << r.err;
}

TEST(Session, RunUntilStopsThereAndZoomIsChosen) {
  const Result r = RunScript("until", R"S(
load CASE
set "Until (ms)" 0.01
click "Go"
wait frames=6
expect time == 1e-5
expect "State" == paused
select "Zoom" "contact line"
expect "Zoom" == "contact line"
)S",
                             fs::temp_directory_path() / "droplab_session_until");
  EXPECT_EQ(r.code, 0) << r.err;
}

// The Run panel's time is the time of the frame it is drawn into (the caption's), playing or
// paused: the engine steps to the frame's time before the panels are drawn.
TEST(Session, TheRunPanelShowsTheFramesTime) {
  const Result r = RunScript("frame_time", R"S(
load CASE
expect "Time" == frame
click "Play"
wait frames=3
expect "Time" == frame
expect time == frame
wait frames=2
click "Pause"
expect "Time" == frame
expect time > 1e-5
)S",
                             fs::temp_directory_path() / "droplab_session_frame_time");
  EXPECT_EQ(r.code, 0) << r.err;
}

// The contact-line zoom of a drop at the start (a tangent circle, its full height) in a frame
// of another aspect: the wall along the bottom edge and the drop's top inside the frame.
TEST(Session, TheContactLineZoomShowsTheWallAndTheWholeDrop) {
  const fs::path out = fs::temp_directory_path() / "droplab_session_zoom";
  const Result r = RunScript("zoom", R"S(
load CASE
select "Zoom" "contact line"
screenshot zoom.png 640x320
)S",
                             out);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::vector<unsigned char> px = Pixels(out / "zoom.png");
  ASSERT_EQ(px.size(), 640u * 320 * 4);
  const auto row_has = [&](int y, int r0, int g0, int b0) {
    for (int x = 0; x < 640; ++x) {
      const unsigned char* p = &px[(y * 640 + x) * 4];
      if (std::abs(p[0] - r0) < 8 && std::abs(p[1] - g0) < 8 && std::abs(p[2] - b0) < 8)
        return true;
    }
    return false;
  };
  int last_oil = -1, first_oil = -1, wall_rows = 0;
  for (int y = 0; y < 320; ++y) {
    if (row_has(y, 230, 159, 0)) {
      if (first_oil < 0) first_oil = y;
      last_oil = y;
    }
    wall_rows += row_has(y, 128, 128, 128) && y > 240;
  }
  EXPECT_GT(wall_rows, 10);      // the floor's particles along the bottom
  EXPECT_GT(first_oil, 30 + 2);  // the drop's top below the caption, not cut by the frame
  EXPECT_GT(last_oil, 200);      // and its base down at the floor
}

TEST(Session, ScreenshotsShowThePanelsOnlyWhenAskedAndRepeatExactly) {
  const std::string script = R"(
load CASE
click "Play"
wait frames=2
screenshot on.png
show panels off
screenshot off.png
)";
  const fs::path a = fs::temp_directory_path() / "droplab_session_shot_a";
  const fs::path b = fs::temp_directory_path() / "droplab_session_shot_b";
  ASSERT_EQ(RunScript("shot", script, a).code, 0);
  ASSERT_EQ(RunScript("shot", script, b).code, 0);
  EXPECT_EQ(Slurp(a / "on.png"), Slurp(b / "on.png"));
  EXPECT_EQ(Slurp(a / "off.png"), Slurp(b / "off.png"));
  // The "Case" panel's title bar starts at (10, 34), below the caption: ImGui's title colour
  // there with the panels, the scene without them.
  const std::vector<unsigned char> on = Pixels(a / "on.png"), off = Pixels(a / "off.png");
  ASSERT_EQ(on.size(), 1280u * 720 * 4);
  const size_t at = (39 * 1280 + 80) * 4;
  EXPECT_NE(std::vector<unsigned char>(on.begin() + at, on.begin() + at + 3),
            std::vector<unsigned char>(off.begin() + at, off.begin() + at + 3));
  // "Play" was clicked last, so Run is the focused window and Case has the inactive colour.
  ImGui::CreateContext();
  ImGui::StyleColorsDark();
  const ImVec4 title = ImGui::GetStyle().Colors[ImGuiCol_TitleBg];
  ImGui::DestroyContext();
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(on[at + c], 255 * (&title.x)[c], 2) << c;
}

// The Record panel writes a PNG sequence; the Plots panel draws each curve with its reference
// as a line (pixels of the reference colour inside the plots' column); a new spacing resets the
// run and keeps the live contact angle.
TEST(Session, RecordPanelPlotsAndSpacing) {
  const fs::path out = fs::temp_directory_path() / "droplab_session_record";
  const Result r = RunScript("record", R"(
load CASE time.output_interval=1e-6
record start frames
click "Play"
wait frames=3
record stop
screenshot plots.png
expect "Record" == ""
set "Contact angle" 90
set "Spacing" 10
expect engine.dx == 10e-6
expect engine.contact_angle == 90
expect step == 0
expect "State" == paused
)",
                             out);
  ASSERT_EQ(r.code, 0) << r.err;
  int pngs = 0;
  for (const auto& e : fs::directory_iterator(out / "frames"))
    pngs += e.path().extension() == ".png";
  // the click frames, three waits and the stop click's frames, all while recording
  EXPECT_GE(pngs, 6);
  const std::vector<unsigned char> px = Pixels(out / "plots.png");
  ASSERT_EQ(px.size(), 1280u * 720 * 4);
  int reference = 0;
  for (int y = 0; y < 400; ++y)
    for (int x = 900; x < 1280; ++x) {
      const unsigned char* p = &px[(y * 1280 + x) * 4];
      reference += p[0] == 230 && p[1] == 159 && p[2] == 0;
    }
  EXPECT_GT(reference, 4 * 100);  // four dashed lines of about 190 pixels each
}

TEST(Session, BadScriptsFailWithTheirLineAndLeaveAPlayableMovie) {
  const fs::path out = fs::temp_directory_path() / "droplab_session_bad";
  // A line that is no command is refused before the script starts: nothing is run or written.
  Result r =
      RunScript("unknown", "load CASE\nrecord start m.mp4\nwait frames=3\nfrobnicate\n", out);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("unknown.session:4: unknown command 'frobnicate'"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out / "m.mp4"));
  r = RunScript("frames", "load CASE\nwait frames=lots\n", out);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("frames.session:2: wait frames=: expected a whole number"),
            std::string::npos)
      << r.err;

  // One that fails while it runs stops there and leaves the movie playable.
  r = RunScript("widget", "load CASE\nrecord start m.mp4\nwait frames=3\nclick \"Launch\"\n", out);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("widget.session:4: no widget \"Launch\" on screen"), std::string::npos)
      << r.err;
  EXPECT_GE(test::DecodedFrames((out / "m.mp4").string()), 3);

  r = RunScript("outside", "load CASE\nclick \"Record\"\n", out, "640x360");  // too small for it
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("outside.session:2: widget \"Record\" lies outside the 640x360 frame"),
            std::string::npos)
      << r.err;

  r = RunScript("expect", "load CASE\nexpect engine.contact_angle == 45\n", out);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("expect.session:2: expected engine.contact_angle == 45"), std::string::npos)
      << r.err;
}

// Where the walls differ, the Wall box picks the wall whose three sliders are shown; a slider
// moves that wall alone (app/README.md's tank, walls at 45 and 90 degrees, as a user wrote it);
// the Case box lists every case beside it.
TEST(Session, TheWallBoxPicksTheWallWhoseSlidersAreShown) {
  const fs::path out = test::TempOut("session_walls");
  const std::string tank = test::CasePath("tank");
  const Result r = RunScript(
      "walls",
      "load " + tank +
          R"( surface.contact_angle=45 walls.top.contact_angle=90 walls.bottom.contact_angle=90
expect "Wall" == Left
expect "Left wall angle" == 45
select "Wall" "Top"
expect "Top wall angle" == 90
drag "Top wall angle" 100
expect walls.top.contact_angle == 100
expect walls.left.contact_angle == 45
select "Mode" "normal"
select "Case" "incline"
expect "Case" == incline
expect gravity.x == 1.3e4
)",
      out);
  EXPECT_EQ(r.code, 0) << r.err;
}

}  // namespace
}  // namespace droplab
