#pragma once
// Reading a PNG back into RGBA (stb_image), for comparing frames.
#include <cstdint>
#include <string>
#include <vector>

namespace droplab {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // rows top to bottom
};

// False, with a reason in `error`, for a file that cannot be read or is not a PNG.
bool ReadPng(const std::string& path, Image& image, std::string* error);
// The largest image read, in pixels (8192 x 8192, the largest frame DropLab writes): a header
// that claims more is refused before decoding, so a broken file cannot take gigabytes.
inline constexpr long long kMaxPngPixels = 8192LL * 8192;

// The same from the bytes of a file; `name` names it in messages. The fuzz target lowers
// `max_pixels` so that each input decodes in milliseconds.
bool ReadPngBytes(const std::string& bytes, const std::string& name, Image& image, std::string* error,
                  long long max_pixels = kMaxPngPixels);

}  // namespace droplab
