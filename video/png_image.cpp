#include "png_image.h"

#include <stb_image.h>  // compiled into Debian's libstb: no implementation here

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>

namespace droplab {

bool ReadPng(const std::string& path, Image& image, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = path + ": cannot open";
    return false;
  }
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  return ReadPngBytes(bytes, path, image, error);
}

namespace {

// Whether every chunk (4-byte length, type, data, CRC) fits in what is left of the file.
// stb_image trusts the lengths and allocates what they claim: a 77-byte file asked for 2 GB.
bool ChunksFit(const std::string& bytes) {
  const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
  std::uint64_t at = 8;  // after the signature
  while (at + 8 <= bytes.size()) {
    const std::uint64_t length = (std::uint64_t(b[at]) << 24) | (std::uint64_t(b[at + 1]) << 16) |
                                 (std::uint64_t(b[at + 2]) << 8) | std::uint64_t(b[at + 3]);
    if (at + 12 + length > bytes.size()) return false;
    at += 12 + length;
  }
  return true;
}

}  // namespace

bool ReadPngBytes(const std::string& bytes, const std::string& path, Image& image, std::string* error,
                  long long max_pixels) {
  // stb_image reads many formats; a regression check compares PNGs only.
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() < 8 || std::memcmp(bytes.data(), kSignature, 8) != 0) {
    *error = path + ": not a PNG";
    return false;
  }
  int w = 0, h = 0, n = 0;
  const auto* raw = reinterpret_cast<const unsigned char*>(bytes.data());
  if (bytes.size() > static_cast<size_t>(INT32_MAX)) {
    *error = path + ": too large a file";
    return false;
  }
  if (!ChunksFit(bytes)) {
    *error = path + ": broken PNG (a chunk is longer than the file)";
    return false;
  }
  if (!stbi_info_from_memory(raw, static_cast<int>(bytes.size()), &w, &h, &n)) {
    *error = path + ": broken PNG (" + stbi_failure_reason() + ")";
    return false;
  }
  if (static_cast<long long>(w) * h > max_pixels) {
    *error = path + ": " + std::to_string(w) + "x" + std::to_string(h) + " is larger than the " +
             std::to_string(max_pixels) + " pixels read";
    return false;
  }
  unsigned char* data = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(bytes.data()),
                                              static_cast<int>(bytes.size()), &w, &h, &n, 4);
  if (!data) {
    *error = path + ": broken PNG (" + stbi_failure_reason() + ")";
    return false;
  }
  image.width = w;
  image.height = h;
  image.rgba.assign(data, data + static_cast<size_t>(w) * h * 4);
  stbi_image_free(data);
  return true;
}

}  // namespace droplab
