// PNG and MP4 writers: PNGs read back equal to the frame; an MP4 of N frames decodes to N frames
// of the right size and duration.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include <stb_image.h>  // compiled into Debian's libstb

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include "video/mp4_writer.h"
#include "video/png_writer.h"

namespace droplab {
namespace {

namespace fs = std::filesystem;

std::vector<std::uint8_t> Pattern(int w, int h, int seed) {
  std::vector<std::uint8_t> px(static_cast<size_t>(w) * h * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = &px[(static_cast<size_t>(y) * w + x) * 4];
      p[0] = static_cast<std::uint8_t>(x * 3 + seed);
      p[1] = static_cast<std::uint8_t>(y * 5);
      p[2] = static_cast<std::uint8_t>((x ^ y) + 7 * seed);
      p[3] = 255;
    }
  return px;
}

TEST(Png, SequenceReadsBackAsWritten) {
  const fs::path dir = fs::temp_directory_path() / "droplab_png_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const int w = 64, h = 48;
  {
    PngSequenceWriter writer(dir.string(), 2);
    for (int k = 0; k < 5; ++k) writer.Write(k, w, h, Pattern(w, h, k));
    ASSERT_TRUE(writer.Finish());
  }
  for (int k = 0; k < 5; ++k) {
    int rw, rh, n;
    unsigned char* data = stbi_load((dir / PngFrameName(k)).c_str(), &rw, &rh, &n, 4);
    ASSERT_NE(data, nullptr) << k;
    EXPECT_EQ(rw, w);
    EXPECT_EQ(rh, h);
    EXPECT_EQ(std::vector<std::uint8_t>(data, data + w * h * 4), Pattern(w, h, k)) << k;
    stbi_image_free(data);
  }
  EXPECT_FALSE(fs::exists(dir / (PngFrameName(0) + ".tmp")));
}

struct Probe {
  int frames = 0, width = 0, height = 0;
  double duration = 0;
};

Probe Decode(const std::string& path) {
  Probe p;
  AVFormatContext* fmt = nullptr;
  if (avformat_open_input(&fmt, path.c_str(), nullptr, nullptr) < 0) return p;
  avformat_find_stream_info(fmt, nullptr);
  const int s = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  const AVCodecParameters* par = fmt->streams[s]->codecpar;
  const AVCodec* dec = avcodec_find_decoder(par->codec_id);
  AVCodecContext* ctx = avcodec_alloc_context3(dec);
  avcodec_parameters_to_context(ctx, par);
  avcodec_open2(ctx, dec, nullptr);
  p.width = par->width;
  p.height = par->height;
  p.duration = fmt->duration / static_cast<double>(AV_TIME_BASE);
  AVPacket* pkt = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  const auto receive = [&] {
    while (avcodec_receive_frame(ctx, frame) == 0) ++p.frames;
  };
  while (av_read_frame(fmt, pkt) >= 0) {
    if (pkt->stream_index == s && avcodec_send_packet(ctx, pkt) >= 0) receive();
    av_packet_unref(pkt);
  }
  avcodec_send_packet(ctx, nullptr);
  receive();
  av_frame_free(&frame);
  av_packet_free(&pkt);
  avcodec_free_context(&ctx);
  avformat_close_input(&fmt);
  return p;
}

TEST(Mp4, DecodesToTheFramesWritten) {
  const fs::path path = fs::temp_directory_path() / "droplab_mp4_test.mp4";
  const int w = 320, h = 240, fps = 25, n = 37;
  std::string error;
  {
    auto mp4 = Mp4Writer::Open(path.string(), w, h, fps, &error);
    ASSERT_TRUE(mp4) << error;
    for (int k = 0; k < n; ++k) ASSERT_TRUE(mp4->Write(Pattern(w, h, k)));
    ASSERT_TRUE(mp4->Close());
  }
  const Probe p = Decode(path.string());
  EXPECT_EQ(p.frames, n);
  EXPECT_EQ(p.width, w);
  EXPECT_EQ(p.height, h);
  EXPECT_NEAR(p.duration, static_cast<double>(n) / fps, 1.0 / fps);
}

TEST(Mp4, SameFramesSameBytes) {
  const fs::path a = fs::temp_directory_path() / "droplab_mp4_a.mp4";
  const fs::path b = fs::temp_directory_path() / "droplab_mp4_b.mp4";
  for (const fs::path& p : {a, b}) {
    std::string error;
    auto mp4 = Mp4Writer::Open(p.string(), 160, 120, 30, &error);
    ASSERT_TRUE(mp4) << error;
    for (int k = 0; k < 20; ++k) mp4->Write(Pattern(160, 120, k));
    mp4->Close();
  }
  EXPECT_EQ(fs::file_size(a), fs::file_size(b));
  std::ifstream fa(a, std::ios::binary), fb(b, std::ios::binary);
  const std::string sa((std::istreambuf_iterator<char>(fa)), {}), sb((std::istreambuf_iterator<char>(fb)), {});
  EXPECT_EQ(sa, sb);
}

TEST(Mp4, OddSizeIsRefused) {
  std::string error;
  EXPECT_FALSE(Mp4Writer::Open((fs::temp_directory_path() / "odd.mp4").string(), 321, 240, 30, &error));
  EXPECT_NE(error.find("even"), std::string::npos);
}

}  // namespace
}  // namespace droplab
