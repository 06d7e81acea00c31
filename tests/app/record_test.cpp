// droplab record: bad input refused before the simulation, the same recording twice gives the
// same bytes, and SIGINT leaves a playable movie.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include "app/record_command.h"
#include "engine/test_paths.h"

namespace droplab {
namespace {

namespace fs = std::filesystem;

int Record(std::vector<std::string> args) {
  args.insert(args.begin(), {"droplab", "record", test::CasePath("wetting")});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return RecordCommand(static_cast<int>(argv.size()), argv.data());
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
  testing::internal::CaptureStderr();
  const int code = Record(args);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(code, 1);
  EXPECT_NE(err.find(GetParam().expected), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out / "movie.mp4"));
}

INSTANTIATE_TEST_SUITE_P(
    Kinds, RecordBadInput,
    ::testing::Values(
        Bad{"mode", {"--mode", "rainbow", "--mp4", "OUT"}, "--mode: unknown mode 'rainbow'"},
        Bad{"overlay", {"--overlay", "interface,glitter", "--mp4", "OUT"}, "unknown overlay 'glitter'"},
        Bad{"size_zero", {"--size", "0x720", "--mp4", "OUT"}, "1 to 8192"},
        Bad{"size_huge", {"--size", "9000x720", "--mp4", "OUT"}, "1 to 8192"},
        Bad{"zoom_outside", {"--zoom", "0,0,1,1", "--mp4", "OUT"}, "--zoom: the rectangle must lie inside"},
        Bad{"unwritable", {"--mp4", "/proc/droplab/movie.mp4"}, "--mp4: cannot write to the folder"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Record, SameRecordingTwiceGivesTheSameBytes) {
  const fs::path a = fs::temp_directory_path() / "droplab_rec_a", b = fs::temp_directory_path() / "droplab_rec_b";
  for (const fs::path& d : {a, b}) {
    fs::remove_all(d);
    ASSERT_EQ(Record({"--set", "time.end=20e-6", "--frame-dt", "5e-6", "--size", "320x180",
                      "--png", (d / "png").string(), "--mp4", (d / "m.mp4").string()}),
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

TEST(Record, InterruptLeavesAPlayableMovie) {
  const char* bin = DROPLAB_BIN;
  const fs::path movie = fs::temp_directory_path() / "droplab_rec_sigint.mp4";
  fs::remove(movie);
  const std::string cases = test::CasePath("wetting");
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    execl(bin, bin, "record", cases.c_str(), "--set", "time.end=1e-3", "--frame-dt", "1e-6", "--size",
          "320x180", "--mp4", movie.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Let it make some frames, then interrupt it as Ctrl-C would.
  std::this_thread::sleep_for(std::chrono::seconds(4));
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_GT(CountFrames(movie.string()), 3);
}

}  // namespace
}  // namespace droplab
