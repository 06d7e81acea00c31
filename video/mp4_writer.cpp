#include "mp4_writer.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace droplab {

struct Mp4Writer::Impl {
  AVFormatContext* fmt = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  SwsContext* sws = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  int width = 0, height = 0;

  bool Drain(bool flushing) {
    for (;;) {
      const int r = avcodec_receive_packet(codec, packet);
      if (r == AVERROR(EAGAIN) || (flushing && r == AVERROR_EOF)) return true;
      if (r < 0) return false;
      if (packet->duration == 0) packet->duration = 1;
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      if (av_interleaved_write_frame(fmt, packet) < 0) return false;
    }
  }
  ~Impl() {
    av_packet_free(&packet);
    av_frame_free(&frame);
    sws_freeContext(sws);
    avcodec_free_context(&codec);
    if (fmt) {
      if (fmt->pb) avio_closep(&fmt->pb);
      avformat_free_context(fmt);
    }
  }
};

std::unique_ptr<Mp4Writer> Mp4Writer::Open(const std::string& path, int width, int height, int fps,
                                           std::string* error) {
  const auto fail = [&](const std::string& why) -> std::unique_ptr<Mp4Writer> {
    if (error) *error = path + ": " + why;
    return nullptr;
  };
  if (width % 2 || height % 2) return fail("MP4 frames need an even width and height");
  av_log_set_level(AV_LOG_ERROR);
  std::unique_ptr<Mp4Writer> w(new Mp4Writer());
  w->impl_ = std::make_unique<Impl>();
  Impl& m = *w->impl_;
  m.width = width;
  m.height = height;
  if (avformat_alloc_output_context2(&m.fmt, nullptr, "mp4", path.c_str()) < 0 || !m.fmt)
    return fail("cannot set up an MP4 file");
  const AVCodec* enc = avcodec_find_encoder_by_name("libx264");
  if (!enc) enc = avcodec_find_encoder(AV_CODEC_ID_MPEG4);
  if (!enc) return fail("no H.264 or MPEG-4 encoder in this libavcodec");
  m.stream = avformat_new_stream(m.fmt, nullptr);
  m.codec = avcodec_alloc_context3(enc);
  m.codec->width = width;
  m.codec->height = height;
  m.codec->time_base = AVRational{1, fps};
  m.codec->framerate = AVRational{fps, 1};
  m.codec->pix_fmt = AV_PIX_FMT_YUV420P;
  m.codec->gop_size = 2 * fps;
  m.codec->color_primaries = AVCOL_PRI_BT709;
  m.codec->color_trc = AVCOL_TRC_BT709;
  m.codec->colorspace = AVCOL_SPC_BT709;
  m.codec->color_range = AVCOL_RANGE_MPEG;
  m.codec->thread_count = 2;  // fixed: x264's output depends on it
  m.codec->flags |= AV_CODEC_FLAG_BITEXACT;
  if (m.fmt->oformat->flags & AVFMT_GLOBALHEADER) m.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  AVDictionary* opts = nullptr;
  if (std::string(enc->name) == "libx264") {
    av_dict_set(&opts, "preset", "ultrafast", 0);
    av_dict_set(&opts, "crf", "18", 0);
    // Pins the SIMD path: otherwise output bytes depend on leftover heap contents (notes).
    av_dict_set(&opts, "x264-params", "asm=avx2", 0);
  } else {
    m.codec->bit_rate = 8'000'000;
  }
  const int opened = avcodec_open2(m.codec, enc, &opts);
  av_dict_free(&opts);
  if (opened < 0) return fail("the encoder did not open");
  avcodec_parameters_from_context(m.stream->codecpar, m.codec);
  m.stream->time_base = m.codec->time_base;
  m.fmt->flags |= AVFMT_FLAG_BITEXACT;
  if (avio_open(&m.fmt->pb, path.c_str(), AVIO_FLAG_WRITE) < 0) return fail("cannot create the file");
  AVDictionary* mux = nullptr;
  av_dict_set(&mux, "movflags", "+faststart", 0);
  const int header = avformat_write_header(m.fmt, &mux);
  av_dict_free(&mux);
  if (header < 0) return fail("cannot write the MP4 header");
  m.sws = sws_getContext(width, height, AV_PIX_FMT_RGBA, width, height, AV_PIX_FMT_YUV420P,
                         SWS_BILINEAR | SWS_ACCURATE_RND | SWS_BITEXACT, nullptr, nullptr, nullptr);
  const int* coeffs = sws_getCoefficients(SWS_CS_ITU709);
  sws_setColorspaceDetails(m.sws, coeffs, 1, coeffs, 0, 0, 1 << 16, 1 << 16);
  m.frame = av_frame_alloc();
  m.frame->format = AV_PIX_FMT_YUV420P;
  m.frame->width = width;
  m.frame->height = height;
  av_frame_get_buffer(m.frame, 0);
  m.packet = av_packet_alloc();
  return w;
}

Mp4Writer::~Mp4Writer() { Close(); }

bool Mp4Writer::Write(const std::vector<std::uint8_t>& rgba) {
  Impl& m = *impl_;
  if (closed_ || rgba.size() != static_cast<size_t>(m.width) * m.height * 4) return false;
  if (av_frame_make_writable(m.frame) < 0) return false;
  const uint8_t* src[1] = {rgba.data()};
  const int stride[1] = {4 * m.width};
  sws_scale(m.sws, src, stride, 0, m.height, m.frame->data, m.frame->linesize);
  m.frame->pts = frames_++;
  if (avcodec_send_frame(m.codec, m.frame) < 0) return false;
  return m.Drain(false);
}

bool Mp4Writer::Close() {
  if (closed_ || !impl_) return true;
  closed_ = true;
  Impl& m = *impl_;
  bool ok = avcodec_send_frame(m.codec, nullptr) >= 0 && m.Drain(true);
  ok = av_write_trailer(m.fmt) >= 0 && ok;
  return ok;
}

}  // namespace droplab
