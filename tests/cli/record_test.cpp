// droplab record: bad input refused before the simulation, the same recording twice gives the
// same bytes, and SIGINT leaves a playable movie.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include "app/cli/command_line.h"
#include "support/capture.h"
#include "support/test_paths.h"

namespace droplab {
namespace {

namespace fs = std::filesystem;

int Record(std::vector<std::string> args) {
  args.insert(args.begin(), {"droplab", "record", test::CasePath("wetting")});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return Main(static_cast<int>(argv.size()), argv.data());
}

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

int CountFrames(const std::string& path) {
  AVFormatContext* fmt = nullptr;
  if (avformat_open_input(&fmt, path.c_str(), nullptr, nullptr) < 0) return -1;
  avformat_find_stream_info(fmt, nullptr);
  const int s = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  const AVCodec* dec = avcodec_find_decoder(fmt->streams[s]->codecpar->codec_id);
  AVCodecContext* ctx = avcodec_alloc_context3(dec);
  avcodec_parameters_to_context(ctx, fmt->streams[s]->codecpar);
  avcodec_open2(ctx, dec, nullptr);
  AVPacket* pkt = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  int n = 0;
  while (av_read_frame(fmt, pkt) >= 0) {
    if (pkt->stream_index == s && avcodec_send_packet(ctx, pkt) >= 0)
      while (avcodec_receive_frame(ctx, frame) == 0) ++n;
    av_packet_unref(pkt);
  }
  avcodec_send_packet(ctx, nullptr);
  while (avcodec_receive_frame(ctx, frame) == 0) ++n;
  av_frame_free(&frame);
  av_packet_free(&pkt);
  avcodec_free_context(&ctx);
  avformat_close_input(&fmt);
  return n;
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
  EXPECT_EQ(CountFrames((a / "m.mp4").string()), 5);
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

TEST(Record, InterruptLeavesAPlayableMovie) {
  const char* bin = DROPLAB_BIN;
  const fs::path movie = fs::temp_directory_path() / "droplab_rec_sigint.mp4";
  const fs::path frames = fs::temp_directory_path() / "droplab_rec_sigint_png";
  fs::remove(movie);
  fs::remove_all(frames);
  const std::string cases = test::CasePath("wetting");
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    execl(bin, bin, "record", cases.c_str(), "--set", "time.end=1e-3", "--frame-dt", "1e-6",
          "--size", "320x180", "--mp4", movie.c_str(), "--png", frames.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait until the fifth frame is on disk (each PNG is renamed into place once written, after
  // the same frame went to the MP4), then interrupt it as Ctrl-C would. The bound is generous:
  // a record that makes no frames fails here instead of hanging.
  const fs::path fifth = frames / "frame_000004.png";
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  int status = 0;
  bool exited = false;
  while (!fs::exists(fifth) && std::chrono::steady_clock::now() < give_up) {
    if (waitpid(pid, &status, WNOHANG) == pid) {
      exited = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_FALSE(exited) << "droplab record ended before its fifth frame";
  if (!fs::exists(fifth)) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    FAIL() << "no fifth frame in 5 minutes";
  }
  kill(pid, SIGINT);
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_GE(CountFrames(movie.string()), 5);
}

}  // namespace
}  // namespace droplab
