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

}  // namespace droplab
