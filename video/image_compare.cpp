#include "image_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace droplab {
namespace {

// The largest channel difference of pixel p.
int PixelDifference(const Image& a, const Image& b, size_t p) {
  int d = 0;
  for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(int(a.rgba[4 * p + c]) - int(b.rgba[4 * p + c])));
  return d;
}

}  // namespace

Comparison CompareImages(const Image& expected, const Image& actual, int channel_threshold) {
  Comparison r;
  r.pixels = static_cast<long long>(expected.width) * expected.height;
  double squared = 0;
  for (long long p = 0; p < r.pixels; ++p) {
    const int d = PixelDifference(expected, actual, p);
    r.max_channel = std::max(r.max_channel, d);
    r.differing += d > channel_threshold;
    for (int c = 0; c < 3; ++c) {
      const double e = double(expected.rgba[4 * p + c]) - double(actual.rgba[4 * p + c]);
      squared += e * e;
    }
  }
  r.fraction = r.pixels ? double(r.differing) / r.pixels : 0;
  const double mse = r.pixels ? squared / (3.0 * r.pixels) : 0;
  r.psnr = mse > 0 ? 10 * std::log10(255.0 * 255.0 / mse) : std::numeric_limits<double>::infinity();
  return r;
}

Image DiffImage(const Image& expected, const Image& actual, int channel_threshold) {
  Image out;
  out.width = actual.width;
  out.height = actual.height;
  out.rgba.resize(actual.rgba.size());
  const size_t pixels = static_cast<size_t>(actual.width) * actual.height;
  for (size_t p = 0; p < pixels; ++p) {
    std::uint8_t* o = &out.rgba[4 * p];
    if (PixelDifference(expected, actual, p) > channel_threshold) {
      o[0] = 255, o[1] = 0, o[2] = 255;
    } else {
      const std::uint8_t* a = &actual.rgba[4 * p];
      // Luma, squeezed into 40..140 so the marks stand out on any background.
      const double y = 0.2126 * a[0] + 0.7152 * a[1] + 0.0722 * a[2];
      o[0] = o[1] = o[2] = static_cast<std::uint8_t>(40 + y * 100 / 255);
    }
    o[3] = 255;
  }
  return out;
}

}  // namespace droplab
