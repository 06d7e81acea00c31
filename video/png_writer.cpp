#include "png_writer.h"

#include <stb_image_write.h>  // compiled into Debian's libstb: no implementation here

#include <cstdio>
#include <filesystem>

namespace droplab {

bool WritePng(const std::string& path, int width, int height,
              const std::vector<std::uint8_t>& rgba) {
  const std::string tmp = path + ".tmp";
  if (!stbi_write_png(tmp.c_str(), width, height, 4, rgba.data(), 4 * width)) return false;
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  return !ec;
}

std::string EncodePng(int width, int height, int channels, const std::uint8_t* pixels) {
  std::string out;
  const auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), size);
  };
  if (!stbi_write_png_to_func(append, &out, width, height, channels, pixels, channels * width))
    out.clear();
  return out;
}

std::string PngFrameName(long long index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "frame_%06lld.png", index);
  return buf;
}

PngSequenceWriter::PngSequenceWriter(std::string dir, int workers)
    : dir_(std::move(dir)), max_queue_(static_cast<size_t>(2 * std::max(workers, 1))) {
  for (int k = 0; k < std::max(workers, 1); ++k) threads_.emplace_back([this] { Work(); });
}

PngSequenceWriter::~PngSequenceWriter() {
  Finish();
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  ready_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void PngSequenceWriter::Write(long long index, int width, int height,
                              std::vector<std::uint8_t> rgba) {
  std::unique_lock lock(mutex_);
  space_.wait(lock, [&] { return jobs_.size() < max_queue_; });
  jobs_.push_back({index, width, height, std::move(rgba)});
  ready_.notify_one();
}

bool PngSequenceWriter::Finish() {
  std::unique_lock lock(mutex_);
  space_.wait(lock, [&] { return jobs_.empty() && busy_ == 0; });
  return !failed_;
}

void PngSequenceWriter::Work() {
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      ready_.wait(lock, [&] { return stop_ || !jobs_.empty(); });
      if (jobs_.empty()) return;
      job = std::move(jobs_.front());
      jobs_.pop_front();
      ++busy_;
    }
    const bool ok = WritePng(dir_ + "/" + PngFrameName(job.index), job.width, job.height, job.rgba);
    {
      std::lock_guard lock(mutex_);
      --busy_;
      failed_ = failed_ || !ok;
    }
    space_.notify_all();
  }
}

}  // namespace droplab
