#pragma once
// A PNG sequence frame_000000.png, frame_000001.png, ... written by worker threads (encoding a
// 720p PNG takes about ten times as long as drawing it). Each file is written under a temporary
// name and renamed, so the folder only ever holds complete PNGs. Finish() waits for all.
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace droplab {

// The PNG file's bytes of an image of 3 (RGB) or 4 (RGBA) channels, rows top to bottom; empty
// on failure.
std::string EncodePng(int width, int height, int channels, const std::uint8_t* pixels);
// Writes one RGBA image (rows top to bottom) as a PNG, atomically. False on failure.
bool WritePng(const std::string& path, int width, int height,
              const std::vector<std::uint8_t>& rgba);
std::string PngFrameName(long long index);  // "frame_000042.png"

class PngSequenceWriter {
 public:
  PngSequenceWriter(std::string dir, int workers);
  ~PngSequenceWriter();
  // Queues the frame; blocks while more than a few frames per worker wait, so memory stays bounded.
  void Write(long long index, int width, int height, std::vector<std::uint8_t> rgba);
  // Waits for every queued frame; false if any failed to write.
  bool Finish();

 private:
  struct Job {
    long long index;
    int width, height;
    std::vector<std::uint8_t> rgba;
  };
  void Work();
  std::string dir_;
  std::mutex mutex_;
  std::condition_variable ready_, space_;
  std::deque<Job> jobs_;
  std::vector<std::thread> threads_;
  size_t max_queue_;
  int busy_ = 0;
  bool stop_ = false, failed_ = false;
};

}  // namespace droplab
