#pragma once
// An H.264 / yuv420p MP4 (libavcodec, libavformat, libswscale; libx264 where the library has
// it, else MPEG-4 part 2) at a fixed frame rate. Frames are RGBA, rows top to bottom, even width
// and height. Close() flushes the encoder and writes the index: a movie is playable once closed,
// and the destructor closes. The same frames give the same bytes: x264's thread count and
// instruction set are fixed (mp4_writer.cpp), since its output depends on them.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace droplab {

class Mp4Writer {
 public:
  // nullptr and a reason in `error` when the file or the encoder cannot be opened.
  static std::unique_ptr<Mp4Writer> Open(const std::string& path, int width, int height, int fps,
                                         std::string* error);
  ~Mp4Writer();
  bool Write(const std::vector<std::uint8_t>& rgba);
  bool Close();
  long long frames() const { return frames_; }

 private:
  Mp4Writer() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  long long frames_ = 0;
  bool closed_ = false;
};

}  // namespace droplab
