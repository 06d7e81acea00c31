#pragma once
// Comparing two frames of the same size pixel by pixel, and a picture of where they differ.
#include <cstdint>

#include "png_image.h"

namespace droplab {

struct Comparison {
  int max_channel = 0;           // largest |difference| of any channel (R, G, B, A), 0-255
  long long differing = 0;       // pixels with some channel differing by more than the threshold
  long long pixels = 0;
  double fraction = 0;           // differing / pixels
  double psnr = 0;               // dB over R, G, B; +inf for identical images
};

// Both images must have the same size.
Comparison CompareImages(const Image& expected, const Image& actual, int channel_threshold);

// The actual frame in dimmed grey, with every pixel that differs by more than the threshold
// in magenta (255, 0, 255), which the grey never is.
Image DiffImage(const Image& expected, const Image& actual, int channel_threshold);

}  // namespace droplab
