// The PNG reader behind droplab compare: every input is an image or a reason. Images up to
// 512 x 512 pixels are decoded (the reader's own limit, 8192 x 8192, takes seconds per input
// under ASan); larger headers take the same refusal path as the real limit.
#include <cstddef>
#include <cstdint>
#include <string>

#include "video/png_image.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  droplab::Image image;
  std::string error;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  if (droplab::ReadPngBytes(bytes, "fuzz.png", image, &error, 512 * 512) &&
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4)
    __builtin_trap();
  return 0;
}
